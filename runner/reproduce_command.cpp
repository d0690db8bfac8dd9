// rrtbench reproduce: an experiment plan end to end into a results directory
// (runner/engine/experiment_run.h), with the plan narrowed or changed by the flags.
#include <cmath>
#include <iostream>
#include <sstream>

#include "runner/args.h"
#include "runner/commands.h"
#include "runner/engine/experiment_run.h"
#include "runner/experiment.h"
#include "runner/parallel.h"
#include "runner/tables.h"

namespace rrtbench::cli {
namespace {

// "TASK[/VARIANT]: S s" of the plan's first time-limited scenario, or "".
std::string first_time_limited(const ExperimentPlan& plan) {
  for (const PlanTask& t : plan.tasks)
    for (const PlanVariant& v : t.variants)
      if (std::isfinite(v.scenario.planner.time_limit_s)) {
        std::ostringstream text;
        text << t.base().scenario.name << (v.name == kBaseVariant ? "" : "/" + v.name) << ": "
             << v.scenario.planner.time_limit_s << " s";
        return text.str();
      }
  return "";
}

}  // namespace

int reproduce_command(const std::vector<std::string>& argv) {
  const Args args(argv, {"plan", "tasks", "trials", "jobs", "seed", "out", "shard", "max-runs", "paper", "time-limit"});
  no_positional(args);
  ExperimentPlan plan;
  try {
    plan = load_experiment_plan(args.get("plan").value_or("scenarios/experiments/paper.json"));
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  if (auto t = args.get("tasks")) keep_tasks(plan, parse_task_list(*t));
  if (auto t = args.get("trials")) set_trials(plan, static_cast<int>(parse_integer(*t, "--trials", 1, 1'000'000)));
  if (auto t = args.get("time-limit")) set_time_limit(plan, parse_time_limit(*t));
  if (auto s = args.get("seed"))
    plan.base_seed = static_cast<std::uint64_t>(parse_integer(*s, "--seed", 0, std::numeric_limits<long long>::max()));
  ExperimentOptions o;
  o.jobs = static_cast<int>(parse_integer(args.get("jobs").value_or(std::to_string(default_jobs())), "--jobs", 1, 1024));
  if (auto s = args.get("shard")) std::tie(o.shard, o.shards) = parse_shard(*s);
  o.max_runs = parse_integer(args.get("max-runs").value_or("-1"), "--max-runs", -1, std::numeric_limits<int>::max());
  o.paper_dir = args.get("paper").value_or(o.paper_dir);
  o.out = args.get("out").value_or(o.out.string());
  try {
    check_paper_files(o.paper_dir);
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("--paper: ") + e.what());
  }
  check_out_is_not_paper(o.out.string(), o.paper_dir);
  check_run_count(plan);
  if (const std::string limited = first_time_limited(plan); !limited.empty())
    std::cerr << "reproduce: warning: runs are time-limited (" << limited
              << "): their results depend on this machine's speed and load\n";
  return run_experiment(plan, o);
}

}  // namespace rrtbench::cli
