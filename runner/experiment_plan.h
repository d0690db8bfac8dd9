#pragma once
// An experiment plan (scenarios/experiments/*.json): which tasks, which planners (default
// ["rrt"]) and which samplers on each, how many random queries and trials, the base seed, and
// the learned samplers' draw method. Validated whole before any run starts.
#include <cstdint>
#include <string>
#include <vector>

#include "core/samplers/discrete_draw.h"
#include "core/scenario.h"

namespace rrtbench::cli {

struct PlanTask {
  int task = 0;                       // the paper's task number
  std::string scenario_file;          // resolved against the plan's directory
  Scenario scenario;
  int queries = 0;                    // the first `queries` random-query starts of the scenario
  std::vector<std::string> samplers;  // registry names, in the plan's order
};

struct ExperimentPlan {
  std::vector<std::string> planners = {"rrt"};  // planner registry names, run on every task
  std::string name;
  std::string file;
  std::uint64_t content_hash = 0;
  std::uint64_t base_seed = 1;
  int trials = 10;
  DrawMethod draw = DrawMethod::kAlias;
  std::vector<PlanTask> tasks;
};

/// Throws std::runtime_error listing every problem ("FILE: /pointer: what"): unknown keys,
/// unknown planners or samplers, a planner whose parameters a task's scenario lacks, scenarios
/// that do not load, trials or queries <= 0, repeated tasks.
ExperimentPlan load_experiment_plan(const std::string& path);
/// The same for the plan's text; `path` names it in messages and is where its scenario paths are
/// resolved from (the file need not exist).
ExperimentPlan load_experiment_plan_text(const std::string& text, const std::string& path);

}  // namespace rrtbench::cli
