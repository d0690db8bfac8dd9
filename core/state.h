#pragma once
// A state of any model, as a fixed-capacity vector so the planner's hot loop never allocates.
// Coordinates past a model's dimension are kept at 0, so whole-array comparison is exact.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace rrtbench {

inline constexpr int kMaxStateDim = 6;
using State = std::array<double, kMaxStateDim>;

/// Wraps an angle to [-pi, pi).
inline double wrap_angle(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  if (a >= -std::numbers::pi && a < std::numbers::pi) return a;
  a = std::fmod(a + std::numbers::pi, two_pi);
  if (a < 0.0) a += two_pi;
  a -= std::numbers::pi;
  // fmod can round a value just below pi up to pi.
  return a >= std::numbers::pi ? -std::numbers::pi : a;
}

/// |a - b| on the circle, in [0, pi]: the paper's min(|a - b|, 2 pi - |a - b|) (eq. 4), also
/// for angles that are not wrapped.
inline double angle_distance(double a, double b) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double d = std::fabs(a - b);
  if (d > two_pi) d = std::fmod(d, two_pi);
  return std::min(d, two_pi - d);
}

/// The cos and sin of a state's heading (coordinate 2), as a model composed them.
struct HeadingRotation {
  double cos = 1.0;
  double sin = 0.0;
};

/// The coordinates of a model's state: names with units, sampling bounds, which are angles.
/// Invariant: lower[i] < upper[i] for i < dim; angle coordinates are wrapped to [-pi, pi).
struct StateSpace {
  int dim = 0;
  std::vector<std::string> names;  // e.g. "x_m", "theta_rad"
  std::vector<bool> is_angle;
  State lower{};
  State upper{};

  /// Whether coordinate i is an angle whose bounds are the whole circle (then a learned density
  /// on it wraps rather than being cut at its bounds).
  bool spans_circle(int i) const {
    return is_angle[static_cast<std::size_t>(i)] && upper[i] - lower[i] >= 2.0 * std::numbers::pi - 1e-9;
  }

  /// Non-angle coordinates inside [lower, upper]; angles are always inside once wrapped.
  bool contains(const State& s) const {
    for (int i = 0; i < dim; ++i) {
      if (is_angle[i]) continue;
      if (!(s[i] >= lower[i] && s[i] <= upper[i])) return false;
    }
    return true;
  }
};

}  // namespace rrtbench
