#include "core/run_metrics/summary.h"

namespace rrtbench {

const Interval& RunsSummary::of(std::string_view column) const {
  return metric.at(static_cast<std::size_t>(run_metric_index(column)));
}

RunsSummary summarise_runs(const std::vector<const MetricValues*>& runs) {
  const auto& specs = run_metrics();
  const std::size_t success = static_cast<std::size_t>(run_metric_index("success"));
  RunsSummary s;
  s.runs = static_cast<int>(runs.size());
  for (const MetricValues* r : runs) s.successes += (*r)[success] != 0.0;
  for (std::size_t m = 0; m < specs.size(); ++m) {
    if (specs[m].summary == MetricSummary::kProportion) {
      int ones = 0;
      for (const MetricValues* r : runs) ones += (*r)[m] != 0.0;
      s.metric.push_back(wilson_interval(ones, s.runs));
      continue;
    }
    std::vector<double> v;
    for (const MetricValues* r : runs)
      if (specs[m].summary == MetricSummary::kMean || (*r)[success] != 0.0) v.push_back((*r)[m]);
    s.metric.push_back(mean_interval(v));
  }
  return s;
}

}  // namespace rrtbench
