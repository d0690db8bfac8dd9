#include "core/planning/problem.h"

#include <cmath>

#include "core/world.h"

namespace rrtbench {

bool within_tolerance(const StateSpace& space, const State& a, const State& b,
                      const State& tolerance) {
  for (int i = 0; i < space.dim; ++i) {
    const double d = space.is_angle[i] ? angle_distance(a[i], b[i]) : std::fabs(a[i] - b[i]);
    if (!(d <= tolerance[i])) return false;
  }
  return true;
}

bool state_valid(const Problem& p, const State& s) {
  return p.space->contains(s) && p.world->footprint_free(s[0], s[1], s[2]);
}

}  // namespace rrtbench
