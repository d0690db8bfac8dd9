#include "core/run_metrics/summary.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rrtbench {

const Interval& RunsSummary::of(std::string_view column) const {
  return metric.at(static_cast<std::size_t>(run_metric_index(column)));
}

RunsSummary summarise_runs(const std::vector<const MetricValues*>& runs) {
  const auto& specs = run_metrics();
  const std::size_t success = static_cast<std::size_t>(run_metric_index("success"));
  RunsSummary s;
  s.runs = static_cast<int>(runs.size());
  for (const MetricValues* r : runs) s.successes += (*r)[success] != 0.0;  // every runs.csv records success
  for (std::size_t m = 0; m < specs.size(); ++m) {
    std::vector<double> v;  // the runs that count
    for (const MetricValues* r : runs)
      if (specs[m].summary != MetricSummary::kMeanOverSuccesses || (*r)[success] != 0.0) v.push_back((*r)[m]);
    // A run that did not record the metric (NaN: a row of an older runs.csv) leaves it without a
    // summary: one over the other runs would be of fewer runs than the cell says.
    if (std::any_of(v.begin(), v.end(), [](double x) { return std::isnan(x); })) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      s.metric.push_back({nan, nan, nan});
    } else if (specs[m].summary == MetricSummary::kProportion) {
      s.metric.push_back(wilson_interval(static_cast<int>(std::count_if(v.begin(), v.end(), [](double x) { return x != 0.0; })), s.runs));
    } else {
      s.metric.push_back(mean_interval(v));
    }
  }
  return s;
}

}  // namespace rrtbench
