#pragma once
// The sampling distribution an RRT draws x_rand from. One class per distribution, registered
// by name in sampler_registry.cpp.
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "core/random.h"
#include "core/state.h"

namespace rrtbench {

/// What a sampler may depend on: the run's problem, never global settings.
struct SamplerContext {
  const StateSpace* space = nullptr;
  State goal{};
  double goal_bias = 0.05;  // probability of drawing the goal itself, in [0, 1]
};

class Sampler {
 public:
  virtual ~Sampler() = default;
  /// One draw; every random number comes from `rng`. Must not allocate.
  virtual State sample(Rng& rng) = 0;
};

struct SamplerSpec {
  std::string name;
  std::string description;
  std::function<std::unique_ptr<Sampler>(const SamplerContext&)> build;
};

/// The built-in samplers, by name ("uniform", "goal-bias").
std::map<std::string, SamplerSpec> builtin_samplers();

}  // namespace rrtbench
