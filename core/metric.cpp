#include "core/metric.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rrtbench {
namespace {

Metric kinematic_metric(const MetricParams& params, const StateSpace& space) {
  if (space.dim < 3 || space.is_angle[0] || space.is_angle[1] || !space.is_angle[2])
    throw std::invalid_argument("the kinematic metric needs a state (x, y, theta, ...)");
  Metric m;
  m.dim = space.dim;
  for (int i = 0; i < space.dim; ++i) m.is_angle[i] = space.is_angle[i];
  m.position_count = 2;
  m.position_dims[0] = 0;
  m.position_dims[1] = 1;
  m.position_weight = params.at("position_weight");
  const double wx = space.upper[0] - space.lower[0], wy = space.upper[1] - space.lower[1];
  m.position_scale = std::sqrt(wx * wx + wy * wy);
  m.term_weight[2] = params.at("heading_weight") / std::numbers::pi;
  return m;
}

// Eq. 5-7 with one weight per term: rho = rho_k + rho_d,
//   rho_k = x_weight |dx| + y_weight |dy| + heading_weight |dtheta|   (dtheta wrapped, eq. 6)
//   rho_d = velocity_weight (|dVx| + |dVy|) + yaw_rate_weight |dr|    (eq. 7)
// y_weight is our extension: the paper's rho_k has no y term (y_weight = 0 is the literal form).
Metric dynamic_metric(const MetricParams& params, const StateSpace& space) {
  static const std::vector<std::string> kNames = {"x_m",    "y_m",    "theta_rad",
                                                  "vx_mps", "vy_mps", "r_radps"};
  bool ok = space.dim == 6 && space.is_angle.size() == 6;
  for (int i = 0; ok && i < 6; ++i) ok = space.is_angle[i] == (i == 2);
  if (ok && !space.names.empty()) ok = space.names == kNames;
  if (!ok)
    throw std::invalid_argument(
        "the dynamic metric needs the state (x_m, y_m, theta_rad, vx_mps, vy_mps, r_radps)");
  Metric m;
  m.dim = 6;
  m.is_angle[2] = true;
  m.position_count = 0;  // no Euclidean block: every term is an absolute difference
  m.term_weight[0] = params.at("x_weight");
  m.term_weight[1] = params.at("y_weight");
  m.term_weight[2] = params.at("heading_weight");
  m.term_weight[3] = params.at("velocity_weight");
  m.term_weight[4] = params.at("velocity_weight");
  m.term_weight[5] = params.at("yaw_rate_weight");
  return m;
}

}  // namespace

void Metric::to_each(const State* a, int n, const State& b, double* out) const {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  // The operations of between() in its order, for all j at once in loops the compiler
  // vectorises. An angle difference beyond 2 pi needs angle_distance's fmod: those few are
  // recomputed by between() at the end.
  bool refit = false;
  if (dim == 3 && position_count == 2 && position_dims[0] == 0 && position_dims[1] == 1 && is_angle[2] &&
      term_weight[0] == 0.0 && term_weight[1] == 0.0 && term_weight[2] != 0.0) {
    // The kinematic metric on (x, y, theta), in one pass (0 + dx * dx is dx * dx exactly).
    const double factor = position_factor(), w = term_weight[2];
    for (int j = 0; j < n; ++j) {
      const double dx = a[j][0] - b[0], dy = a[j][1] - b[1];
      const double d = std::fabs(a[j][2] - b[2]), other = two_pi - d;
      refit |= d > two_pi;
      out[j] = factor * std::sqrt(dx * dx + dy * dy) + w * std::min(d, other);
    }
  } else if (dim == 6 && position_count == 0 && std::all_of(term_weight.begin(), term_weight.begin() + 6,
                                                              [](double w) { return w != 0.0; })) {
    // The dynamic metric's layout, every coordinate a weighted term, in one pass: the terms
    // in between()'s order, after its 0 for the empty Euclidean block (a finite factor times
    // sqrt(0)).
    for (int j = 0; j < n; ++j) {
      double rho = 0.0;
      for (int i = 0; i < 6; ++i) {
        double d = std::fabs(a[j][i] - b[i]);
        if (is_angle[i]) {
          refit |= d > two_pi;
          d = std::min(d, two_pi - d);
        }
        rho += term_weight[i] * d;
      }
      out[j] = rho;
    }
  } else {  // any other layout, coordinate by coordinate
    for (int j = 0; j < n; ++j) out[j] = 0.0;
    for (int k = 0; k < position_count; ++k) {
      const int i = position_dims[k];
      for (int j = 0; j < n; ++j) {
        const double d = a[j][i] - b[i];
        out[j] += d * d;
      }
    }
    const double factor = position_factor();
    for (int j = 0; j < n; ++j) out[j] = factor * std::sqrt(out[j]);
    for (int i = 0; i < dim; ++i) {
      const double w = term_weight[i];
      if (w == 0.0) continue;
      if (is_angle[i]) {
        for (int j = 0; j < n; ++j) {
          const double d = std::fabs(a[j][i] - b[i]), other = two_pi - d;
          refit |= d > two_pi;
          out[j] += w * std::min(d, other);
        }
      } else {
        for (int j = 0; j < n; ++j) out[j] += w * std::fabs(a[j][i] - b[i]);
      }
    }
  }
  if (refit)
    for (int j = 0; j < n; ++j) out[j] = between(a[j], b);
}

void Metric::position_error_lower_bounds(const double* d, const double* position_error, int n, double* out) const {
  // Moving x and y by e moves the Euclidean block by at most sqrt(2) e and each of their own
  // terms by its weight times e. Every other term is the same double in both, and each value
  // is within about 2 (dim + 2) roundings, relative to its sum of non-negative terms, of its
  // real value: 1e-13 |d| is more than that twice over (and the Lipschitz part is taken a
  // millionth larger for the roundings on x and y's own terms). The subtraction's own rounding
  // is within the room of 1e-13 |d|. An infinite error or d gives -inf or NaN.
  bool in_block = false;
  for (int k = 0; k < position_count; ++k) in_block = in_block || position_dims[k] == 0 || position_dims[k] == 1;
  const double lipschitz =
      term_weight[0] + term_weight[1] + (in_block ? position_factor() * std::numbers::sqrt2 : 0.0);
  const double per_error = lipschitz * (1.0 + 1e-6);
  for (int j = 0; j < n; ++j) out[j] = d[j] - (per_error * position_error[j] + 1e-13 * std::fabs(d[j]));
}

std::map<std::string, MetricSpec> builtin_metrics() {
  std::map<std::string, MetricSpec> metrics;
  metrics["kinematic"] = {
      "kinematic",
      "eq. 2-4: position_weight * |dp| / |diagonal of the position bounds| + heading_weight * "
      "|dtheta| / pi",
      {"position_weight", "heading_weight"},
      kinematic_metric};
  metrics["dynamic"] = {
      "dynamic",
      "eq. 5-7: x_weight * |dx| + y_weight * |dy| + heading_weight * |dtheta| + "
      "velocity_weight * (|dVx| + |dVy|) + yaw_rate_weight * |dr| (y_weight = 0: the paper's "
      "literal x-only form)",
      {"x_weight", "y_weight", "heading_weight", "velocity_weight", "yaw_rate_weight"},
      dynamic_metric};
  return metrics;
}

}  // namespace rrtbench
