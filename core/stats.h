#pragma once
// Summary statistics with 95% confidence intervals. The quantiles are Boost.Math's (exact to
// double precision); the intervals are:
//  - Wilson's score interval for a proportion: E. B. Wilson, "Probable inference, the law of
//    succession, and statistical inference", JASA 22 (1927) 209-212;
//  - Newcombe's method 10 for a difference of independent proportions: R. G. Newcombe,
//    "Interval estimation for the difference between independent proportions: comparison of
//    eleven methods", Statistics in Medicine 17 (1998) 873-890;
//  - Student's t interval for a mean, and for the mean of paired differences (the claims' paired
//    per-query comparison): "Student", "The probable error of a mean", Biometrika 6 (1908) 1-25.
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

/// The two-sided 95% quantile of Student's t with df >= 1 degrees of freedom (the 0.975
/// quantile); throws std::invalid_argument for df < 1.
double student_t95(int df);
/// The two-sided 95% quantile of the standard normal, 1.959963984540054.
double normal_z95();

/// The fewest samples n >= 2 at which a mean of `mean` with standard deviation `sd` (both as
/// observed) has a 95% Student-t interval that excludes 0: the smallest n with
/// t95(n - 1) * sd / sqrt(n) < |mean|. -1 when no n <= max_n does (a mean of 0 never does).
long long samples_to_decide(double mean, double sd, long long max_n);

/// Mean with a 95% Student-t interval. Empty input gives NaN; one value gives a zero-width
/// interval at that value.
Interval mean_interval(const std::vector<double>& values);

}  // namespace rrtbench
