#pragma once
// Summary statistics with 95% confidence intervals.
#include <vector>

namespace rrtbench {

struct Interval {
  double estimate = 0.0;
  double lower = 0.0;
  double upper = 0.0;
};

/// Wilson score interval for a binomial proportion (successes of n), 95%. n = 0 gives [0, 1].
Interval wilson_interval(int successes, int n);

/// The difference of two independent proportions, a/n - b/m, with Newcombe's 95% interval
/// (his method 10: the two Wilson intervals combined). n = 0 or m = 0 gives [-1, 1].
Interval proportion_difference_interval(int a, int n, int b, int m);

/// Mean with a 95% Student-t interval. Empty input gives NaN; one value gives a zero-width
/// interval at that value.
Interval mean_interval(const std::vector<double>& values);

}  // namespace rrtbench
