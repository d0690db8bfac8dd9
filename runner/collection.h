#pragma once
// Algorithm 1 run in parallel for one scenario: the distribution (S and its histograms) and
// what the collection did (every run's seed and outcome), as `collect` and `reproduce` write it.
#include <cstdint>
#include <string>

#include "core/distribution.h"
#include "core/json_reader.h"
#include "core/scenario.h"

namespace rrtbench::cli {

struct CollectionOutcome {
  Distribution distribution;
  OrderedJson info;  // the distribution file's "collection" object
  int runs = 0;
  int successes = 0;
  std::string shape;  // "Q construction queries x T tests"
};

/// Throws std::runtime_error naming the scenario and the runs when no run succeeds (S empty).
/// The result depends on (scenario, base_seed) only, not on `jobs`.
CollectionOutcome run_collection(const Scenario& scenario, std::uint64_t base_seed, int jobs);

}  // namespace rrtbench::cli
