#pragma once
// The sampling distribution a planner draws x_rand from: the interface only. One class per
// distribution, registered by name with what it needs and its own parameters in
// sampler_registry.h.
#include "core/json_reader.h"
#include "core/random.h"
#include "core/state.h"

namespace rrtbench {

class Sampler {
 public:
  virtual ~Sampler() = default;
  /// One draw; every random number comes from `rng`. Must not allocate.
  virtual State sample(Rng& rng) = 0;
  /// Called by every planner before a run's first draw. A sampler with state of its own (Halton's
  /// index and scramble, the counters) starts afresh here, so a sampler reused for several runs
  /// (reproduce and batch keep one per worker) gives each run what a new one would. Must not allocate.
  virtual void begin_run() {}
  /// What the sampler counted over its draws (e.g. draws redrawn because they fell outside the
  /// state bounds), for the run's record; empty for a sampler that counts nothing.
  virtual Json counters() const { return Json::object(); }
};

}  // namespace rrtbench
