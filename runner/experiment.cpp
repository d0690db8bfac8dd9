#include "runner/experiment.h"

#include "core/hashing.h"
#include "core/samplers/discrete_draw.h"
#include "core/seeding.h"

namespace rrtbench::cli {

long double run_count(const ExperimentPlan& plan) {
  long double n = 0;
  for (const PlanTask& task : plan.tasks)
    n += static_cast<long double>(plan.planners.size()) * task.samplers.size() * task.queries * plan.trials;
  return n;
}

std::vector<PlannedRun> expand_plan(const ExperimentPlan& plan) {
  std::vector<PlannedRun> runs;
  for (int t = 0; t < static_cast<int>(plan.tasks.size()); ++t) {
    const PlanTask& task = plan.tasks[t];
    for (int p = 0; p < static_cast<int>(plan.planners.size()); ++p)
      for (int s = 0; s < static_cast<int>(task.samplers.size()); ++s)
        for (int q = 0; q < task.queries; ++q)
          for (int k = 0; k < plan.trials; ++k) {
            PlannedRun r{t, p, s, RunKey{task.scenario.name, std::string(kBaseVariant), plan.planners[p],
                                         task.samplers[s], q, k},
                         0};
            r.seed = run_seed(plan.base_seed, r.key.identity());
            runs.push_back(std::move(r));
          }
  }
  return runs;
}

std::vector<PlannedRun> shard_of(const std::vector<PlannedRun>& runs, int shard, int shards) {
  std::vector<PlannedRun> mine;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(shards)) == shard - 1) mine.push_back(runs[i]);
  return mine;
}

OrderedJson run_config_json(const ExperimentPlan& plan, int shard, int shards) {
  OrderedJson config;
  config["plan"] = plan.file;
  config["plan_hash"] = hash_hex(plan.content_hash);
  config["base_seed"] = plan.base_seed;
  config["trials"] = plan.trials;
  config["draw"] = draw_method_name(plan.draw);
  config["planners"] = plan.planners;
  config["shard"] = std::to_string(shard) + "/" + std::to_string(shards);
  for (const PlanTask& t : plan.tasks) {
    OrderedJson jt;
    jt["task"] = t.task;
    jt["scenario"] = t.scenario_file;
    jt["scenario_hash"] = hash_hex(t.scenario.content_hash);
    jt["queries"] = t.queries;
    jt["samplers"] = t.samplers;
    config["tasks"].push_back(jt);
  }
  return config;
}

}  // namespace rrtbench::cli
