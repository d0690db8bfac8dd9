// The first solution an anytime planner found (for a planner that stops there, the solution).
#include "core/run_metrics/run_metric.h"

namespace rrtbench {

RunMetricSpec first_solution_iteration_metric() {
  return {.column = "first_solution_iteration",
          .table_name = "first_solution_iteration",
          .label = "iteration of the first solution",
          .description = "the iteration at which the first solution was found (0 on a failure)",
          .kind = MetricKind::kInteger,
          .summary = MetricSummary::kMeanOverSuccesses,
          .timing = false,
          .compute = [](const RunView& r) {
            return r.outcome.first_solution_iteration < 0
                       ? 0.0
                       : static_cast<double>(r.outcome.first_solution_iteration);
          }};
}

RunMetricSpec first_path_length_metric() {
  return {.column = "first_path_m",
          .table_name = "first_path_m",
          .label = "first solution's path length (m)",
          .description = "path_length_m of the first solution (0 on a failure)",
          .kind = MetricKind::kReal,
          .summary = MetricSummary::kMeanOverSuccesses,
          .timing = false,
          .compute = [](const RunView& r) { return path_length_m(r.tree, r.outcome.first_path); }};
}

}  // namespace rrtbench
