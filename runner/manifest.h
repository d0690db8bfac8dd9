#pragma once
// DIR/manifest.json (where a run directory's results came from: commit, configuration,
// machine, dependency versions, wall time; last, "runs_csv_version", the version of runs.csv's
// columns, runner/runs_csv.h) and DIR/metrics.json (the run metrics' registry as
// the figures and the report read it: column, table name, label, kind, summary).
#include <string>
#include <vector>

#include "core/json_reader.h"
#include "runner/runs_csv.h"

namespace rrtbench::cli {

struct ManifestInputs {
  OrderedJson config;
  int jobs = 1;
  std::size_t runs = 0;
  std::size_t runs_this_invocation = 0;
  double wall_s = 0.0;         // this invocation's
  double planner_time_s = 0.0;  // the runs' time_s added up
};

/// Writes DIR/manifest.json. The wall time adds up over the invocations that made the results
/// when `resumed` (the same configuration's manifest already there).
void write_manifest(const std::string& dir, const ManifestInputs& in, bool resumed);

/// Writes DIR/manifest.json for `rrtbench table`'s merge of the results directories `inputs`, from
/// their run_config.json and manifest.json: "config" is the inputs' configuration with "shards"
/// (how many were merged) for its "shard"; "git_commit", "git_dirty" and "machine" are those of
/// the runs (the inputs', each value joined with " + " where they differ), "wall_time_s" and
/// "planner_time_s" add up, "inputs" lists each input's own, "merged_by" is this binary's commit.
/// Writes nothing and returns false when the first input has no run_config.json (nothing says
/// what the runs are of). Throws std::runtime_error naming a file that is malformed.
bool write_merge_manifest(const std::string& dir, const std::vector<std::string>& inputs, std::size_t runs);

/// The run metrics' registry.
OrderedJson run_metrics_json();
/// Writes run_metrics_json() to DIR/metrics.json.
void write_metrics_description(const std::string& dir);

}  // namespace rrtbench::cli
