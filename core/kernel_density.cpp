#include "core/kernel_density.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace rrtbench {

State scott_bandwidth(const std::vector<State>& points, int dim, const std::array<bool, kMaxStateDim>& circular) {
  if (points.empty()) throw std::invalid_argument("scott_bandwidth: no points");
  const double n = static_cast<double>(points.size());
  const double factor = std::pow(n, -1.0 / (dim + 4));
  State h{};
  for (int i = 0; i < dim; ++i) {
    double mean = 0.0;
    for (std::size_t j = 0; j < points.size(); ++j) {
      if (!std::isfinite(points[j][i]))
        throw std::invalid_argument("scott_bandwidth: point " + std::to_string(j) + " is not finite");
      mean += points[j][i];
    }
    mean /= n;
    if (circular[static_cast<std::size_t>(i)]) {
      double c = 0.0, s = 0.0;
      for (const State& p : points) {
        c += std::cos(2.0 * std::numbers::pi * p[i]);
        s += std::sin(2.0 * std::numbers::pi * p[i]);
      }
      const double r = std::min(std::hypot(c, s) / n, 1.0);
      const double sigma = r > 0.0 ? std::sqrt(-2.0 * std::log(r)) / (2.0 * std::numbers::pi) : INFINITY;
      h[i] = std::clamp(sigma * factor, kMinBandwidth, 1.0);
      continue;
    }
    double ss = 0.0;
    for (const State& p : points) ss += (p[i] - mean) * (p[i] - mean);
    const double sigma = points.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0;
    h[i] = std::max(sigma * factor, kMinBandwidth);
  }
  return h;
}

double kernel_log_density(const std::vector<State>& points, int dim, const State& bandwidth, const State& x) {
  double norm = 0.0;  // log of the kernel's normalising constant
  for (int i = 0; i < dim; ++i) norm -= std::log(bandwidth[i]) + 0.5 * std::log(2.0 * std::numbers::pi);
  // log-sum-exp over the kernels, shifted by the largest exponent.
  double top = -INFINITY;
  std::vector<double> e(points.size());
  for (std::size_t j = 0; j < points.size(); ++j) {
    double q = 0.0;
    for (int i = 0; i < dim; ++i) {
      const double z = (x[i] - points[j][i]) / bandwidth[i];
      q += z * z;
    }
    e[j] = -0.5 * q;
    top = std::max(top, e[j]);
  }
  if (top == -INFINITY) return top;
  double s = 0.0;
  for (double v : e) s += std::exp(v - top);
  return norm + top + std::log(s) - std::log(static_cast<double>(points.size()));
}

}  // namespace rrtbench
