// The cost SST minimises, for every planner: OMPL's default objective (path length under the
// state space's distance), i.e. the sum of the task metric over the solution path's edges.
#include "core/run_metrics/run_metric.h"

namespace rrtbench {

RunMetricSpec best_cost_metric() {
  return {.column = "best_cost",
          .table_name = "best_cost",
          .label = "best cost (task metric summed over the path)",
          .description = "sum of metric(parent, child) over the final solution path's edges "
                         "(0 on a failure)",
          .kind = MetricKind::kReal,
          .summary = MetricSummary::kMeanOverSuccesses,
          .timing = false,
          .compute = [](const RunView& r) {
            const std::vector<int>& path = r.outcome.path;
            double cost = 0.0;
            for (std::size_t i = 1; i < path.size(); ++i)
              cost += (*r.problem.metric)(r.tree.state[path[i - 1]], r.tree.state[path[i]]);
            return cost;
          }};
}

}  // namespace rrtbench
