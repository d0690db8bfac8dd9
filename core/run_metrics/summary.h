#pragma once
// The one summariser: a group of runs' metrics, each summarised as its spec says (a rate with
// its Wilson 95% interval, or a mean with its Student-t 95% interval, over all runs or over
// the successful ones). Tables, `batch` and `rrtbench-ompl compare` all use it.
#include <vector>

#include "core/run_metrics/run_metric.h"
#include "core/stats.h"

namespace rrtbench {

struct RunsSummary {
  int runs = 0;
  int successes = 0;
  std::vector<Interval> metric;  // aligned with run_metrics(); NaN where no run counts or a run
                                 // that counts has the metric NaN (not recorded)
  const Interval& of(std::string_view column) const;
};

/// Every element is one run's compute_run_metrics().
RunsSummary summarise_runs(const std::vector<const MetricValues*>& runs);

}  // namespace rrtbench
