#pragma once
// An experiment plan run into a results directory, through the engine: per (task, variant) a
// unit, whose learned distribution is read from DIR/distributions/ (a variant's from
// DIR/distributions/VARIANT/) or collected beside the runs that do not need it; finished runs are
// appended to DIR/runs.journal.csv as they complete, so a run that is interrupted (Ctrl-C, kill)
// resumes where it stopped; the outputs (runs.csv, the tables, the OMPL logs, the manifest) are
// written whole at the end, in a fixed order, so they do not depend on threads, shards or
// interruptions. A shard K/N runs every N-th run of the plan (runner/experiment.h).
#include <chrono>
#include <filesystem>
#include <string>

#include "runner/experiment_plan.h"

namespace rrtbench::cli {

struct ExperimentOptions {
  int jobs = 1;
  int shard = 1, shards = 1;
  long long max_runs = -1;  // stop after this many runs of this invocation; -1: no limit
  std::string paper_dir = "results/paper";
  std::filesystem::path out = "results/latest";
};

/// Returns 0 when every run of the shard is done and the outputs are written, 3 when stopped by
/// max_runs (rerunning resumes). Throws std::runtime_error for a directory that holds another
/// configuration's unfinished runs or files that are not a run's, and for a failed run.
int run_experiment(const ExperimentPlan& plan, const ExperimentOptions& options);

}  // namespace rrtbench::cli
