#pragma once
// The sampling distribution an RRT draws x_rand from. One class per distribution, registered
// by name in sampler_registry.cpp.
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "core/random.h"
#include "core/samplers/discrete_draw.h"
#include "core/state.h"

namespace rrtbench {

struct Distribution;  // core/distribution.h

/// What a sampler may depend on: the run's problem, never global settings. A sampler copies
/// what it needs from `distribution` when it is built; `space` must outlive the sampler.
struct SamplerContext {
  const StateSpace* space = nullptr;
  State goal{};
  double goal_bias = 0.05;  // probability of drawing the goal itself, in [0, 1]
  /// The learned S and its histograms (custom, custom-joint; required by them, unused by the
  /// others). Must have been built for `space`'s bounds.
  const Distribution* distribution = nullptr;
  DrawMethod draw = DrawMethod::kAlias;  // how custom samplers draw a bin (same distribution)
  /// Beyond the paper: probability of a U-PDF sample instead of a custom one, in [0, 1]. At 0
  /// no extra random number is drawn, so the stream is the paper's.
  double uniform_mix = 0.0;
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

/// The built-in samplers, by name ("uniform", "goal-bias", "custom", "custom-joint").
std::map<std::string, SamplerSpec> builtin_samplers();

}  // namespace rrtbench
