// What the planner's outcome says directly.
#include "core/run_metrics/run_metric.h"

namespace rrtbench {

RunMetricSpec success_metric() {
  return {.column = "success",
          .table_name = "success_rate",
          .label = "success rate",
          .description = "the goal was reached within the iteration budget (the planner's goal test)",
          .kind = MetricKind::kBoolean,
          .summary = MetricSummary::kProportion,
          .timing = false,
          .compute = [](const RunView& r) { return r.outcome.success ? 1.0 : 0.0; }};
}

RunMetricSpec iterations_metric() {
  return {.column = "iterations",
          .table_name = "",
          .label = "iterations",
          .description = "iterations run, failed extensions included",
          .kind = MetricKind::kInteger,
          .summary = MetricSummary::kMean,
          .timing = false,
          .compute = [](const RunView& r) { return static_cast<double>(r.outcome.iterations); }};
}

RunMetricSpec collision_checks_metric() {
  return {.column = "collision_checks",
          .table_name = "",
          .label = "collision checks",
          .description = "validity tests of candidate states",
          .kind = MetricKind::kInteger,
          .summary = MetricSummary::kMean,
          .timing = false,
          .compute = [](const RunView& r) { return static_cast<double>(r.outcome.collision_checks); }};
}

RunMetricSpec time_metric() {
  return {.column = "time_s",
          .table_name = "",
          .label = "planning time (s)",
          .description = "wall time of the planner's run",
          .kind = MetricKind::kReal,
          .summary = MetricSummary::kMean,
          .timing = true,
          .compute = [](const RunView& r) { return r.outcome.time_s; }};
}

}  // namespace rrtbench
