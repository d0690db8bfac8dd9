#pragma once
// Run seeds derived from what a run is, never from when or where it ran: the same identity
// (base seed, task, variant, planner, sampler, query, trial) gives the same seed whatever the
// order, the number of threads or the shard.
#include <cstdint>
#include <string_view>

#include "core/hashing.h"
#include "core/random.h"

namespace rrtbench {

/// The identity parts that leave a seed as it was before planners and variants were part of
/// it: the paper's planner on the scenario as written.
inline constexpr std::string_view kDefaultPlanner = "rrt";
inline constexpr std::string_view kBaseVariant = "base";

/// What a run is. `sampler` is a sampler's name in its plan (its registry name unless the plan
/// configures it), or "collect" for Algorithm 1's runs.
struct RunIdentity {
  std::string_view task;
  std::string_view variant = kBaseVariant;
  std::string_view planner = kDefaultPlanner;
  std::string_view sampler;
  std::uint64_t query = 0;
  std::uint64_t trial = 0;
};

inline std::uint64_t run_seed(std::uint64_t base, const RunIdentity& id) {
  std::uint64_t x = base;
  std::uint64_t h = splitmix64(x);
  auto mix = [&](std::uint64_t part) {
    x = h ^ part;
    h = splitmix64(x);
  };
  for (std::uint64_t part : {fnv1a64(id.task), fnv1a64(id.sampler), id.query, id.trial}) mix(part);
  // A default part adds nothing, so (rrt, base) runs keep the seeds they had before; any other
  // value changes the seed, and adding a planner or variant changes no other run's seed.
  if (id.planner != kDefaultPlanner) mix(fnv1a64("planner=") ^ fnv1a64(id.planner));
  if (id.variant != kBaseVariant) mix(fnv1a64("variant=") ^ fnv1a64(id.variant));
  return h >> 1;  // fits a signed 64-bit integer, so it survives JSON and CSV tools unchanged
}

}  // namespace rrtbench
