#pragma once
// Run seeds derived from what a run is, never from when or where it ran: the same
// (base seed, task, sampler, query, trial) gives the same seed whatever the order, the number of
// threads or the shard.
#include <cstdint>
#include <string_view>

#include "core/random.h"

namespace rrtbench {

inline std::uint64_t fnv1a64(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

inline std::uint64_t run_seed(std::uint64_t base, std::string_view task, std::string_view sampler,
                              std::uint64_t query, std::uint64_t trial) {
  std::uint64_t x = base;
  std::uint64_t h = splitmix64(x);
  for (std::uint64_t part : {fnv1a64(task), fnv1a64(sampler), query, trial}) {
    x = h ^ part;
    h = splitmix64(x);
  }
  return h >> 1;  // fits a signed 64-bit integer, so it survives JSON and CSV tools unchanged
}

}  // namespace rrtbench
