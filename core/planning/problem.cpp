#include "core/planning/problem.h"

#include <cmath>

namespace rrtbench {

bool within_tolerance(const StateSpace& space, const State& a, const State& b,
                      const State& tolerance) {
  for (int i = 0; i < space.dim; ++i) {
    const double d = space.is_angle[i] ? angle_distance(a[i], b[i]) : std::fabs(a[i] - b[i]);
    if (!(d <= tolerance[i])) return false;
  }
  return true;
}

}  // namespace rrtbench
