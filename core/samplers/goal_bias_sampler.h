#pragma once
// GB-PDF (MSL's RRTGoalBias::ChooseState): one uniform draw u; the goal state itself when
// u < goal_bias, otherwise a U-PDF sample.
#include "core/samplers/uniform_sampler.h"

namespace rrtbench {

class GoalBiasSampler final : public Sampler {
 public:
  GoalBiasSampler(const StateSpace& space, const State& goal, double goal_bias)
      : uniform_(space), goal_(goal), goal_bias_(goal_bias) {}
  State sample(Rng& rng) override {
    if (rng.uniform01() < goal_bias_) return goal_;
    return uniform_.sample(rng);
  }

 private:
  UniformSampler uniform_;
  State goal_;
  double goal_bias_;
};

}  // namespace rrtbench
