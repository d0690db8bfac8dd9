#pragma once
// An experiment's runs aggregated into the paper's tables, beside the paper's figures.
//
// Paper files (results/paper/): table2.csv (tasks 1-3), table3.csv (task 4), table4.csv (task 5),
// columns task,sampler,tree_density,connectivity,path_vertices,path_m,success_rate[,notes]; an
// empty cell is a figure we do not compare against. table1.csv is the collection (Table 1).
// claims.csv: id,description,task,metric,sampler_a,sampler_b,direction -- one comparative
// statement of the paper's text per row, "metric(sampler_a) direction metric(sampler_b)" on one
// task, direction ">" or "<". Paper task N is the scenario named "taskN" in runs.csv.
//
// Metrics, per run: tree_density = tree_vertices, connectivity, path_vertices and path_m
// (path_length_m) over successful runs only, success_rate = success as 0/1.
//
// write_tables writes, each file atomically, doubles as %.6g (NaN and "none" as empty):
//   table.csv       one row per (task, sampler) with runs: each metric's mean and 95% interval
//                   (Student t over runs; Wilson for the success rate), ordered by task
//                   (task2 before task10) then uniform, goal-bias, custom, custom-joint, others.
//   comparison.csv  every cell of the paper's tables with a value, in the paper files' order:
//                   ours, our interval, ours - paper, whether the paper's value is inside; ours
//                   empty where the (task, sampler) has no runs or the metric no value.
//   claims.csv      every claim, judged on the paired difference over random queries (below).
//   collection.csv  Table 1 beside ours, the layout of scripts/collection_table.py.
//
// A claim's paired difference: for each query run by both samplers on the task, the mean over
// its trials of metric(a) minus that of metric(b) (a path metric skips a query where either side
// has no successful run); the estimate is the mean of these differences over queries with a 95%
// Student-t interval (mean_interval). Verdict: "holds" when the interval lies entirely on the
// claimed side of 0, "does not hold" when entirely on the other, "inconclusive" otherwise or with
// fewer than 2 paired queries, "not run" when either sampler has no runs on the task.
// Pairing needs every run of a (task, query) to start from the same state: write_tables throws
// std::runtime_error otherwise.
#include <string>
#include <vector>

#include "core/stats.h"
#include "runner/runs_csv.h"

namespace rrtbench::cli {

/// The paper's sampler order, as the registry spells the names.
inline const std::vector<std::string> kPaperSamplerOrder = {"uniform", "goal-bias", "custom",
                                                            "custom-joint"};
/// The metric columns of the paper's tables, in their order.
inline const std::vector<std::string> kTableMetrics = {"tree_density", "connectivity",
                                                       "path_vertices", "path_m", "success_rate"};

struct PaperCell {
  int task = 0;
  std::string sampler;
  std::string metric;
  double value = 0.0;
};

struct Claim {
  std::string id;
  std::string description;
  int task = 0;
  std::string metric;  // one of kTableMetrics
  std::string sampler_a;
  std::string sampler_b;
  char direction = '>';  // metric(a) direction metric(b)
};

struct ClaimResult {
  std::string verdict;  // "holds", "does not hold", "inconclusive", "not run"
  int n_queries = 0;    // queries paired
  Interval difference;  // mean over queries of the per-query a - b; NaN when n_queries == 0
};

/// The paper's table cells with a value, from table2.csv, table3.csv and table4.csv of
/// paper_dir, in file order. Throws std::runtime_error "FILE: line N: ..." on a malformed file.
std::vector<PaperCell> read_paper_tables(const std::string& paper_dir);
/// claims.csv (format above); throws std::runtime_error on a malformed file, an unknown metric
/// or direction, or a repeated id.
std::vector<Claim> read_claims(const std::string& path);

/// The paired comparison above for one claim over `rows` (any tasks and samplers).
ClaimResult evaluate_claim(const std::vector<RunRow>& rows, const Claim& claim);

/// Writes table.csv, comparison.csv, claims.csv and collection.csv into out_dir (which must
/// exist), reading the paper's files from paper_dir and Table 1's "ours" from the distribution
/// files (their "m" and "collection" objects).
void write_tables(const std::vector<RunRow>& rows, const std::string& paper_dir,
                  const std::vector<std::string>& distribution_files, const std::string& out_dir);

/// The scenario name of paper task N: "taskN".
std::string paper_task_name(int task);

}  // namespace rrtbench::cli
