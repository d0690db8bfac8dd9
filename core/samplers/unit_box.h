#pragma once
// The learned densities (gmm, kde) live on the normalised state r in [0, 1]^dim (eq. 10). A
// point drawn from one is mapped back to a state here: an angle whose bounds are the whole
// circle wraps (r - floor(r): the density continues across +-pi, as the heading does); any other
// coordinate outside [0, 1] makes the point out of bounds, and the sampler redraws it (so the
// draws follow the density truncated to the bounds).
#include <algorithm>
#include <cmath>

#include "core/state.h"

namespace rrtbench {

class UnitBox {
 public:
  explicit UnitBox(const StateSpace& space) : space_(space) {
    for (int i = 0; i < space.dim; ++i) wraps_[i] = space.spans_circle(i);
  }

  /// Whether coordinate i's value v is in bounds (always, for a wrapping heading).
  bool inside(int i, double v) const { return wraps_[i] || (v >= 0.0 && v <= 1.0); }

  /// The state of r, or false when r is out of bounds.
  bool to_state(State& r, State& s) const {
    for (int i = 0; i < space_.dim; ++i) {
      if (wraps_[i]) {
        r[i] -= std::floor(r[i]);
      } else if (!(r[i] >= 0.0 && r[i] <= 1.0)) {
        return false;
      }
      s[i] = std::clamp(space_.lower[i] + r[i] * (space_.upper[i] - space_.lower[i]), space_.lower[i], space_.upper[i]);
    }
    return true;
  }

 private:
  const StateSpace& space_;
  bool wraps_[kMaxStateDim] = {};
};

}  // namespace rrtbench
