#pragma once
// The sampling distribution a planner draws x_rand from: the interface only. One class per
// distribution, registered by name with what it needs and its own parameters in
// sampler_registry.h.
#include "core/random.h"
#include "core/state.h"

namespace rrtbench {

class Sampler {
 public:
  virtual ~Sampler() = default;
  /// One draw; every random number comes from `rng`. Must not allocate.
  virtual State sample(Rng& rng) = 0;
};

}  // namespace rrtbench
