// The solution path at the end of the run (for an anytime planner, its best one).
#include <cmath>

#include "core/run_metrics/run_metric.h"

namespace rrtbench {

double path_length_m(const Tree& tree, const std::vector<int>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const State& a = tree.state[path[i - 1]];
    const State& b = tree.state[path[i]];
    length += std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  return length;
}

RunMetricSpec path_vertices_metric() {
  return {.column = "path_vertices",
          .table_name = "path_vertices",
          .label = "vertices in path",
          .description = "vertices of the solution path, root included (0 on a failure)",
          .kind = MetricKind::kInteger,
          .summary = MetricSummary::kMeanOverSuccesses,
          .timing = false,
          .compute = [](const RunView& r) { return static_cast<double>(r.outcome.path.size()); }};
}

RunMetricSpec path_length_metric() {
  return {.column = "path_length_m",
          .table_name = "path_m",
          .label = "path length (m)",
          .description = "sum of the Euclidean (x, y) steps along the solution path (0 on a failure)",
          .kind = MetricKind::kReal,
          .summary = MetricSummary::kMeanOverSuccesses,
          .timing = false,
          .compute = [](const RunView& r) { return path_length_m(r.tree, r.outcome.path); }};
}

}  // namespace rrtbench
