#pragma once
// What a run measures, as registered functions of (problem, tree, outcome), computed once,
// after the planner returns and outside it. runs.csv's columns, table.csv's cells, the claims
// and the figures' labels all come from run_metrics(), in its order. Adding a metric is one
// file returning its RunMetricSpec and one entry in run_metric_registry.cpp, and, as it is a new
// runs.csv column, a new version in runner/runs_csv.cpp's table.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/planning/planner.h"

namespace rrtbench {

/// What a metric is computed from.
struct RunView {
  const Problem& problem;
  const Tree& tree;
  const PlanOutcome& outcome;
};

enum class MetricKind { kBoolean, kInteger, kReal };

/// How table.csv summarises a metric over the runs of a cell.
enum class MetricSummary {
  kProportion,         // a 0/1 metric: the rate with its Wilson 95% interval
  kMean,               // the mean over all runs with a Student-t 95% interval
  kMeanOverSuccesses,  // the same over the successful runs only (the value is 0 on a failure)
};

struct RunMetricSpec {
  std::string column;      // runs.csv column, e.g. "tree_vertices"
  std::string table_name;  // table.csv, claims and the paper's files, e.g. "tree_density";
                           // empty when the metric is in runs.csv only
  std::string label;       // for figures, with its unit, e.g. "tree density (vertices)"
  std::string description;
  MetricKind kind = MetricKind::kReal;
  MetricSummary summary = MetricSummary::kMean;
  bool timing = false;  // depends on the machine: left out of behaviour comparisons and hashes
  std::function<double(const RunView&)> compute;
};

/// The registry, in column order; the timing metrics come last.
const std::vector<RunMetricSpec>& run_metrics();

/// One value per entry of run_metrics(), in its order (integers and booleans are exact).
using MetricValues = std::vector<double>;

MetricValues compute_run_metrics(const Problem& problem, const Tree& tree,
                                 const PlanOutcome& outcome);

/// The index in run_metrics() of a runs.csv column; throws std::invalid_argument otherwise.
int run_metric_index(std::string_view column);
/// The metric tabulated as `table_name`, or null.
const RunMetricSpec* table_metric(std::string_view table_name);
/// The table names of the tabulated metrics, in registry order.
std::vector<std::string> table_metric_names();

/// The metric `column` of `values`; throws std::invalid_argument for an unknown column.
double metric_value(const MetricValues& values, std::string_view column);

/// Sum of the Euclidean (x, y) steps between consecutive vertices of `path`.
double path_length_m(const Tree& tree, const std::vector<int>& path);

}  // namespace rrtbench
