#pragma once
// An experiment's runs aggregated into tables, beside the paper's figures (runner/paper_files.h).
// A cell is a (task, variant, planner, sampler) with runs; every tabulated run metric is
// summarised as its spec says (core/run_metrics/summary.h).
//
// write_tables writes, each file atomically, doubles as %.6g (NaN as empty):
//   table.csv            one row per cell: runs, successes, then for every tabulated metric (in
//                        the registry's order) its estimate and 95% interval, NAME, NAME_ci_low,
//                        NAME_ci_high; ordered by task (task2 before task10), variant (base
//                        first), planner (rrt first), then uniform, goal-bias, custom,
//                        custom-joint, others.
//   comparison.csv       every cell of the paper's tables with a value, in the paper files' order,
//                        against our (task, base, rrt, sampler): ours, our interval, ours - paper,
//                        whether the paper's value is inside; ours empty where there is no run.
//   claims.csv           every claim of the paper's claims.csv, judged on the paired difference
//                        over random queries (below).
//   transfer_claims.csv  the same for transfer_claims.csv, when the runs have more than one planner.
//   collection.csv       Table 1 beside ours, the layout of scripts/collection_table.py.
//
// A claim's paired difference: for each query run by both samplers of the claim's task and
// planner (variant base), the mean over its trials of metric(a) minus that of metric(b) (a
// metric summarised over successes skips a query where either side has no successful run); the
// estimate is the mean of these differences over queries with a 95% Student-t interval.
// Verdict: "holds" when the interval lies entirely on the claimed side of 0, "does not hold" when
// entirely on the other, "inconclusive" otherwise or with fewer than 2 paired queries, "not run"
// when either sampler has no runs on the task with that planner, "not recorded" when a run that
// counts has the metric not recorded (a row of an older runs.csv). With the verdict, the number of
// paired queries (at the same trials per query) that the observed effect would need to be decided
// either way: (t95 * sd / sqrt(n) < |mean|), sd the observed standard deviation of the per-query
// differences -- the size a decisive rerun plans for (scenarios/experiments/decisive.json). Pairing needs every run of a
// (task, variant, query) to start from the same state: write_tables throws std::runtime_error
// otherwise.
#include <string>
#include <vector>

#include "core/stats.h"
#include "runner/paper_files.h"
#include "runner/runs_csv.h"

namespace rrtbench::cli {

struct ClaimResult {
  std::string verdict;  // "holds", "does not hold", "inconclusive", "not run", "not recorded"
  int n_queries = 0;    // queries paired
  Interval difference;  // mean over queries of the per-query a - b; NaN when n_queries == 0
  int trials_per_query = 0;  // the most runs of one sampler on one paired query
  /// The fewest paired queries (of trials_per_query trials each) at which the observed mean
  /// difference, with the observed spread between queries, would be decided at 95%
  /// (samples_to_decide); -1 when it never would (no difference observed) or with < 2 queries.
  long long queries_to_decide = -1;
};

/// The most queries queries_to_decide looks at: beyond it a claim is called undecidable here.
inline constexpr long long kMaxQueriesToDecide = 1'000'000;

/// The paired comparison above for one claim over `rows` (any tasks, planners and samplers).
ClaimResult evaluate_claim(const std::vector<RunResult>& rows, const Claim& claim);

/// The claims' rows of claims.csv / transfer_claims.csv (paper values only for planner rrt).
std::string claims_csv(const std::vector<Claim>& claims, const std::vector<PaperCell>& paper,
                       const std::vector<RunResult>& rows);
std::string table_csv(const std::vector<RunResult>& rows);
std::string comparison_csv(const std::vector<PaperCell>& paper, const std::vector<RunResult>& rows);
/// Table 1 beside the collections described by the distribution files.
std::string collection_csv(const std::string& table1_path, const std::vector<std::string>& files);

/// Reads every paper file write_tables needs from paper_dir and throws std::runtime_error
/// naming the first bad one, so a bad --paper is found before the runs, not after them.
void check_paper_files(const std::string& paper_dir);

/// Throws std::runtime_error when out_dir is paper_dir, under any spelling of either: the tables
/// would replace the paper's claims.csv and transfer_claims.csv with ours.
void check_out_is_not_paper(const std::string& out_dir, const std::string& paper_dir);

/// Writes the files above into out_dir (which must exist), reading the paper's files from
/// paper_dir and Table 1's "ours" from the distribution files. Everything is computed before
/// the first file is written.
void write_tables(const std::vector<RunResult>& rows, const std::string& paper_dir,
                  const std::vector<std::string>& distribution_files, const std::string& out_dir);

/// "task2" before "task10": a trailing number compares by value.
bool task_less(const std::string& a, const std::string& b);
/// The order of table rows: task_less, then base first, rrt first, the paper's sampler order.
bool cell_less(const RunKey& a, const RunKey& b);

/// %.6g, NaN as empty.
std::string table_number(double v);

}  // namespace rrtbench::cli
