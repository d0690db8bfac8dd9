#pragma once
// Algorithm 1 run in parallel for one scenario: the distribution (S and its histograms) and
// what the collection did (every run's seed and outcome), as `collect` and `reproduce` write it.
#include <cstdint>
#include <memory>
#include <string>

#include "core/distribution.h"
#include "core/json_reader.h"
#include "core/scenario.h"
#include "core/seeding.h"

namespace rrtbench::cli {

struct CollectionOutcome {
  Distribution distribution;
  OrderedJson info;  // the distribution file's "collection" object
  int runs = 0;
  int successes = 0;
  std::string shape;  // "Q construction queries x T tests"
};

/// Algorithm 1's runs as separate pieces of work, so that a scheduler can run them beside other
/// work on one pool of workers: run(i, w) for every i < runs() (any order, any threads, each
/// worker index w < jobs used by one thread at a time), then finish().
class CollectionRuns {
 public:
  /// `variant`: the plan variant `scenario` is (its runs' seeds are the variant's own).
  CollectionRuns(const Scenario& scenario, std::uint64_t base_seed, int jobs, std::string variant = std::string(kBaseVariant));
  ~CollectionRuns();
  int runs() const;
  void run(int index, int worker);
  /// Throws std::runtime_error naming the scenario and the runs when no run succeeded (S empty).
  /// The result depends on (scenario, base_seed, variant) only, not on the order or the threads.
  CollectionOutcome finish() const;

 private:
  struct Work;
  std::unique_ptr<Work> work_;
};

}  // namespace rrtbench::cli
