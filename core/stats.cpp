#include "core/stats.h"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rrtbench {

double normal_z95() {
  static const double z = boost::math::quantile(boost::math::complement(boost::math::normal(), 0.025));
  return z;
}

double student_t95(int df) {
  if (df < 1) throw std::invalid_argument("student_t95: degrees of freedom " + std::to_string(df) + " < 1");
  return boost::math::quantile(boost::math::complement(boost::math::students_t(static_cast<double>(df)), 0.025));
}

long long samples_to_decide(double mean, double sd, long long max_n) {
  if (!std::isfinite(mean) || !std::isfinite(sd) || mean == 0.0 || max_n < 2) return -1;
  // The half-width falls as n grows (t95 falls, sqrt(n) rises): bisect for the first n inside.
  auto decided = [&](long long n) {
    const int df = static_cast<int>(std::min<long long>(n - 1, std::numeric_limits<int>::max()));
    return student_t95(df) * sd / std::sqrt(static_cast<double>(n)) < std::fabs(mean);
  };
  if (!decided(max_n)) return -1;
  long long lo = 2, hi = max_n;  // decided(hi)
  while (lo < hi) {
    const long long mid = lo + (hi - lo) / 2;
    if (decided(mid))
      hi = mid;
    else
      lo = mid + 1;
  }
  return lo;
}

Interval wilson_interval(int successes, int n) {
  if (n <= 0) return {0.0, 0.0, 1.0};
  const double p = static_cast<double>(successes) / n, z2 = normal_z95() * normal_z95();
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = normal_z95() * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  // At 0 (or n) successes the bound is exactly 0 (or 1); computed, it rounds to about 1e-18 off,
  // which would put the interval beside its own estimate.
  return {p, successes == 0 ? 0.0 : std::fmax(0.0, centre - half), successes == n ? 1.0 : std::fmin(1.0, centre + half)};
}

Interval proportion_difference_interval(int a, int n, int b, int m) {
  const Interval p = wilson_interval(a, n), q = wilson_interval(b, m);
  const double d = p.estimate - q.estimate;
  if (n <= 0 || m <= 0) return {d, -1.0, 1.0};
  return {d, d - std::hypot(p.estimate - p.lower, q.upper - q.estimate),
          d + std::hypot(p.upper - p.estimate, q.estimate - q.lower)};
}

Interval mean_interval(const std::vector<double>& v) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (v.empty()) return {nan, nan, nan};
  double sum = 0.0;
  for (double x : v) sum += x;
  const double mean = sum / static_cast<double>(v.size());
  if (v.size() == 1) return {mean, mean, mean};
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  const double half = student_t95(static_cast<int>(v.size()) - 1) * sd / std::sqrt(static_cast<double>(v.size()));
  return {mean, mean - half, mean + half};
}

}  // namespace rrtbench
