#include "runner/experiment.h"

#include <algorithm>
#include <cmath>

#include "core/hashing.h"
#include "core/samplers/discrete_draw.h"
#include "core/samplers/sampler_registry.h"
#include "core/seeding.h"
#include "runner/args.h"
#include "runner/engine/planners.h"

namespace rrtbench::cli {

void keep_tasks(ExperimentPlan& plan, const std::vector<int>& tasks) {
  std::vector<PlanTask> kept;
  for (int w : tasks) {
    bool found = false;
    for (PlanTask& pt : plan.tasks)
      if (pt.task == w) {
        kept.push_back(std::move(pt));
        found = true;
      }
    if (!found) throw UsageError("--tasks: task " + std::to_string(w) + " is not in the plan " + plan.file);
  }
  plan.tasks = std::move(kept);
}

void set_trials(ExperimentPlan& plan, int trials) {
  plan.trials = trials;
  for (PlanTask& pt : plan.tasks) pt.trials.reset();
}

void set_time_limit(ExperimentPlan& plan, double limit_s) {
  for (PlanTask& pt : plan.tasks)
    for (PlanVariant& v : pt.variants) v.scenario.planner.time_limit_s = limit_s;
}

void check_run_count(const ExperimentPlan& plan) {
  const long double runs = run_count(plan);
  if (runs > kMaxPlanRuns)
    throw std::runtime_error(plan.file + ": " + std::to_string(static_cast<double>(runs)) +
                             " runs, more than one reproduce holds (" + std::to_string(kMaxPlanRuns) +
                             "); use fewer trials or queries, or split the plan");
}

namespace {

// Whether the plan runs planner p with the task's sampler s: every pair but one the planner
// cannot run (planner_runs_sampler: OMPL's own-draw planners run U-PDF only).
bool plan_runs(const ComponentConfig& planner, const ComponentConfig& sampler) {
  return planner_runs_sampler(registered_planner(planner.component), sampler_spec(sampler.component));
}

}  // namespace

long double run_count(const ExperimentPlan& plan) {
  long double n = 0;
  for (const PlanTask& task : plan.tasks)
    for (const PlanVariant& v : task.variants)
      for (const ComponentConfig& p : plan.planners)
        for (const ComponentConfig& s : v.samplers)
          if (plan_runs(p, s)) n += static_cast<long double>(task.queries) * plan.trials_of(task);
  return n;
}

std::vector<PlannedRun> expand_plan(const ExperimentPlan& plan) {
  std::vector<PlannedRun> runs;
  for (int t = 0; t < static_cast<int>(plan.tasks.size()); ++t) {
    const PlanTask& task = plan.tasks[t];
    for (int v = 0; v < static_cast<int>(task.variants.size()); ++v)
      for (int p = 0; p < static_cast<int>(plan.planners.size()); ++p)
        for (int s = 0; s < static_cast<int>(task.samplers.size()); ++s) {
          if (!task.variants[v].runs_sampler(task.samplers[s].name) || !plan_runs(plan.planners[p], task.samplers[s]))
            continue;
          for (int q = 0; q < task.queries; ++q)
            for (int k = 0; k < plan.trials_of(task); ++k) {
              PlannedRun r{t, v, p, s,
                           RunKey{task.base().scenario.name, task.variants[v].name, plan.planners[p].name,
                                  task.samplers[s].name, q, k},
                           0};
              r.seed = run_seed(plan.base_seed, r.key.identity());
              runs.push_back(std::move(r));
            }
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

namespace {

// An entry as run_config.json writes it: its name alone when the name alone configures the same
// (so a plan of names keeps the configuration it had), else {name, KIND, params}.
OrderedJson entry_json(const ComponentConfig& c, const char* kind, const Json& plain_params) {
  if (c.name == c.component && c.params == plain_params) return c.name;
  OrderedJson j;
  j["name"] = c.name;
  j[kind] = c.component;
  j["params"] = c.params;
  return j;
}

}  // namespace

OrderedJson run_config_json(const ExperimentPlan& plan, int shard, int shards) {
  OrderedJson config;
  config["plan"] = plan.file;
  config["plan_hash"] = hash_hex(plan.content_hash);
  config["base_seed"] = plan.base_seed;
  config["trials"] = plan.trials;
  config["draw"] = draw_method_name(plan.draw);
  config["planners"] = OrderedJson::array();
  for (const ComponentConfig& p : plan.planners) config["planners"].push_back(entry_json(p, "planner", Json::object()));
  config["shard"] = std::to_string(shard) + "/" + std::to_string(shards);
  for (const PlanTask& t : plan.tasks) {
    OrderedJson jt;
    jt["task"] = t.task;
    jt["scenario"] = t.base().scenario_file;
    jt["scenario_hash"] = hash_hex(t.base().scenario.content_hash);
    jt["queries"] = t.queries;
    jt["samplers"] = OrderedJson::array();
    for (const ComponentConfig& s : t.samplers)
      jt["samplers"].push_back(entry_json(s, "sampler", sampler_params(s.component, Json::object(), plan.draw)));
    if (t.trials) jt["trials"] = *t.trials;  // only when set, so other plans keep their configuration
    // The same: only a time-limited scenario's (the scenario's own, or reproduce's --time-limit).
    const double limit = t.base().scenario.planner.time_limit_s;
    if (std::isfinite(limit)) jt["time_limit_s"] = limit;
    // Only when there are any, so a plan without variants keeps the configuration it had.
    for (std::size_t v = 1; v < t.variants.size(); ++v) {
      OrderedJson jv;
      jv["name"] = t.variants[v].name;
      jv["scenario"] = t.variants[v].scenario_file;
      jv["overrides"] = t.variants[v].overrides;
      jv["factor"] = t.variants[v].factor;
      jv["level"] = t.variants[v].level;
      // By name: the task's entries say how each is configured.
      if (names(t.variants[v].samplers) != names(t.samplers)) jv["samplers"] = names(t.variants[v].samplers);
      jv["scenario_hash"] = hash_hex(t.variants[v].scenario.content_hash);
      const double variant_limit = t.variants[v].scenario.planner.time_limit_s;
      if (std::isfinite(variant_limit)) jv["time_limit_s"] = variant_limit;
      jt["variants"].push_back(jv);
    }
    config["tasks"].push_back(jt);
  }
  return config;
}

namespace {

std::string value_at(const Json& j, const std::string& pointer) {
  if (pointer.size() >= 2 && pointer.compare(pointer.size() - 2, 2, "/-") == 0) return "an entry more";  // a diff's append
  const Json::json_pointer p(pointer);
  return j.contains(p) ? j.at(p).dump() : "absent";
}

std::vector<std::string> differing_fields(const Json& a, const Json& b) {
  std::vector<std::string> fields;
  for (const Json& op : Json::diff(a, b)) fields.push_back(op.at("path").get<std::string>());
  return fields;
}

}  // namespace

std::string run_config_difference(const Json& a, const Json& b) {
  const std::vector<std::string> fields = differing_fields(a, b);
  std::string text;
  for (std::size_t i = 0; i < fields.size() && i < 3; ++i)
    text += (i ? ", " : "") + (fields[i].empty() ? "the whole configuration" : fields[i].substr(1)) + " (" + value_at(a, fields[i]) + " vs " + value_at(b, fields[i]) + ")";
  if (fields.size() > 3) text += " and " + std::to_string(fields.size() - 3) + " more";
  return text;
}

std::vector<std::string> edited_scenarios(const Json& was, const Json& now) {
  const std::string suffix = "/scenario_hash";
  std::vector<std::string> files;
  for (const std::string& f : differing_fields(was, now)) {
    if (f.size() <= suffix.size() || f.compare(f.size() - suffix.size(), suffix.size(), suffix) != 0) return {};
    const Json::json_pointer file(f.substr(0, f.size() - suffix.size()) + "/scenario");
    const std::string name = now.contains(file) && now.at(file).is_string() ? now.at(file).get<std::string>() : f;
    // A task's variants made from one file all change with it: the file is named once.
    if (std::find(files.begin(), files.end(), name) == files.end()) files.push_back(name);
  }
  return files;
}

}  // namespace rrtbench::cli
