#pragma once
// U-PDF: every coordinate uniform in [lower, upper) of the state bounds, drawn in state order
// (MSL's RandomState).
#include "core/samplers/sampler.h"

namespace rrtbench {

class UniformSampler final : public Sampler {
 public:
  explicit UniformSampler(const StateSpace& space) : space_(space) {}
  State sample(Rng& rng) override {
    State s{};
    for (int i = 0; i < space_.dim; ++i) s[i] = rng.uniform(space_.lower[i], space_.upper[i]);
    return s;
  }

 private:
  const StateSpace& space_;
};

}  // namespace rrtbench
