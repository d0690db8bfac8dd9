// The tree as it stands at the end of the run.
#include "core/run_metrics/run_metric.h"

namespace rrtbench {

RunMetricSpec tree_vertices_metric() {
  return {.column = "tree_vertices",
          .table_name = "tree_density",
          .label = "tree density (vertices)",
          .description = "vertices in the final tree, root included, pruned ones not",
          .kind = MetricKind::kInteger,
          .summary = MetricSummary::kMean,
          .timing = false,
          .compute = [](const RunView& r) { return static_cast<double>(r.tree.live_vertices()); }};
}

RunMetricSpec added_vertices_metric() {
  return {.column = "added_vertices",
          .table_name = "",
          .label = "added vertices",
          .description = "vertices ever added (the root and later pruning aside)",
          .kind = MetricKind::kInteger,
          .summary = MetricSummary::kMean,
          .timing = false,
          .compute = [](const RunView& r) { return static_cast<double>(r.tree.size() - 1); }};
}

RunMetricSpec connectivity_metric() {
  return {.column = "connectivity",
          .table_name = "connectivity",
          .label = "connectivity (added / iterations)",
          .description = "the fraction of iterations that added a vertex (0 when none ran)",
          .kind = MetricKind::kReal,
          .summary = MetricSummary::kMean,
          .timing = false,
          .compute = [](const RunView& r) {
            const int added = r.tree.size() - 1;
            return r.outcome.iterations > 0 ? static_cast<double>(added) / r.outcome.iterations
                                            : 0.0;
          }};
}

}  // namespace rrtbench
