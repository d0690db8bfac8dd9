#pragma once
// An experiment plan expanded into its runs: every (task, variant, planner, sampler, query,
// trial) in a fixed order, each with its seed; a shard is every N-th of them. The order and
// the seeds depend on the plan only, never on threads, shards or interruptions.
#include <cstdint>
#include <string>
#include <vector>

#include "core/text_file.h"
#include "runner/experiment_plan.h"
#include "runner/runs_csv.h"

namespace rrtbench::cli {

struct PlannedRun {
  int task = 0;     // index into plan.tasks
  int variant = 0;  // index into plan.tasks[task].variants
  int planner = 0;  // index into plan.planners
  int sampler = 0;  // index into plan.tasks[task].samplers
  RunKey key;
  std::uint64_t seed = 0;
};

/// The most runs one plan may expand to: every run is held in memory, planned and done (about
/// 1 kB in all), and its row must keep runs.csv and the journal within what rrtbench reads back.
/// 10^6 is far beyond any study here (the paper's plan has 1,500 runs).
inline constexpr long long kMaxPlanRuns = 1'000'000;
static_assert(kMaxPlanRuns * kMaxRunRowBytes <= kMaxInputFileBytes,
              "a plan's runs.csv must stay readable by read_text_file");

/// The plan narrowed to `tasks` (paper task numbers), in that order. Throws UsageError
/// (runner/args.h) naming a task the plan does not have.
void keep_tasks(ExperimentPlan& plan, const std::vector<int>& tasks);
/// Every task's trials per query, the tasks' own included.
void set_trials(ExperimentPlan& plan, int trials);
/// Every variant's time limit (the collections ignore it: runner/engine/collection.cpp).
void set_time_limit(ExperimentPlan& plan, double limit_s);
/// Throws std::runtime_error when the plan expands to more than kMaxPlanRuns runs.
void check_run_count(const ExperimentPlan& plan);

/// How many runs expand_plan would make, without making them (long double: no overflow).
long double run_count(const ExperimentPlan& plan);

/// Tasks in plan order, then variants (base first), planners, samplers, queries, trials.
std::vector<PlannedRun> expand_plan(const ExperimentPlan& plan);

/// Runs i with i mod shards == shard - 1 (1 <= shard <= shards).
std::vector<PlannedRun> shard_of(const std::vector<PlannedRun>& runs, int shard, int shards);

/// What a directory is a run of: a rerun resumes only the same configuration.
OrderedJson run_config_json(const ExperimentPlan& plan, int shard, int shards);

/// Where two run configurations differ, for messages: "base_seed (1 vs 2), tasks/0/queries
/// (2 vs 3)", at most three fields; empty when they are equal.
std::string run_config_difference(const Json& a, const Json& b);

/// The scenario files whose contents differ between two configurations that differ in nothing
/// else (the scenario was edited), each once; empty otherwise.
std::vector<std::string> edited_scenarios(const Json& was, const Json& now);

}  // namespace rrtbench::cli
