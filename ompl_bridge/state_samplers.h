#pragma once
// Where control::RRT's x_rand comes from:
//  - SeededUniformSampler: OMPL's own uniform sampler, on an RNG seeded from the run's seed
//    (OMPL's global seed would tie a run to everything else the process did);
//  - RrtbenchStateSampler: an rrtbench sampler drawing from the run's rrtbench Rng, so OMPL sees
//    exactly the samples `rrtbench plan` would, and grows the same tree.
#include <cstdint>
#include <stdexcept>

#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "core/random.h"
#include "core/samplers/sampler.h"
#include "ompl_bridge/state_space.h"

namespace rrtbench::omplbridge {

class SeededUniformSampler final : public ob::RealVectorStateSampler {
 public:
  SeededUniformSampler(const ob::StateSpace* space, std::uint32_t seed)
      : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class RrtbenchStateSampler final : public ob::StateSampler {
 public:
  /// `sampler` and `rng` must outlive this object.
  RrtbenchStateSampler(const ob::StateSpace* space, Sampler& sampler, Rng& rng)
      : StateSampler(space), sampler_(sampler), rng_(rng), dim_(static_cast<int>(space->getDimension())) {}
  void sampleUniform(ob::State* state) override { from_state(sampler_.sample(rng_), state, dim_); }
  // control::RRT draws only sampleUniform.
  void sampleUniformNear(ob::State*, const ob::State*, double) override {
    throw std::logic_error("RrtbenchStateSampler: sampleUniformNear is not an rrtbench sampler's");
  }
  void sampleGaussian(ob::State*, const ob::State*, double) override {
    throw std::logic_error("RrtbenchStateSampler: sampleGaussian is not an rrtbench sampler's");
  }

 private:
  Sampler& sampler_;
  Rng& rng_;
  int dim_;
};

}  // namespace rrtbench::omplbridge
