#pragma once
// The run engine: the one place where runs are planned. Every command (plan, batch, collect,
// reproduce, rrtbench-ompl compare) describes its runs as units and runs, and the engine plans
// them on a pool of workers: Algorithm 1's collections first (for the units whose learned
// distribution is not there yet), then the runs in order, each worker keeping one planner and one
// sampler per (unit, planner, sampler) for all its runs. Every run's seed and start come from its
// EngineRun, never from the worker or the order, so results do not depend on the number of
// threads. Finished runs go to the sinks as they complete, and come back in run order.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/distribution.h"
#include "core/planning/planner_registry.h"
#include "core/samplers/sampler_registry.h"
#include "core/scenario.h"
#include "runner/engine/run_result.h"
#include "runner/engine/sink.h"

namespace rrtbench::cli {

/// A planner as a unit's runs build it: the name its runs are keyed by, the registry entry, and
/// the /planner/COMPONENT section it is built with (the scenario's, with a plan's overrides).
struct PlannerSetup {
  std::string name;
  const PlannerSpec* spec = nullptr;
  std::optional<Json> section;
};

/// A sampler as a unit's runs build it: the name its runs are keyed by, the registry entry and
/// its parameters (resolved: SamplerSpec::resolve_params).
struct SamplerSetup {
  std::string name;
  const SamplerSpec* spec = nullptr;
  Json params = Json::object();
};

/// What the runs of one scenario share: a plan's (task, variant), or a command's scenario.
struct RunUnit {
  const Scenario* scenario = nullptr;  // outlives the engine
  std::string variant = std::string(kBaseVariant);
  /// The start of a run of query -1; the scenario's construction start when unset.
  std::optional<State> own_start;
  /// How many random-query starts the unit has: the first `queries` of the scenario's
  /// (/random_queries, drawn with its seed); a run of query q >= 0 starts at the q-th.
  int queries = 0;
  std::vector<PlannerSetup> planners;
  std::vector<SamplerSetup> samplers;
  /// The learned distribution the samplers that need one draw from: given, or, with `collect`,
  /// collected by Algorithm 1 (seeds from collection_seed and the unit's identity) and written
  /// to `distribution_file` before the first run that needs it.
  std::optional<Distribution> distribution;
  std::string distribution_file;
  bool collect = false;
  std::uint64_t collection_seed = 1;
};

/// One run: which unit, planner and sampler (indices into the unit's), its key and its seed.
struct EngineRun {
  std::size_t unit = 0;
  int planner = 0;
  int sampler = 0;
  RunKey key;
  std::uint64_t seed = 0;
};

/// What a unit's collection did, once it is done.
struct CollectionSummary {
  int runs = 0;
  int successes = 0;
  std::string shape;  // "Q construction queries x T tests"
};

class RunEngine {
 public:
  /// Checks every unit before any run: its problem builds, its random-query starts are drawn,
  /// its own start (if any) is valid, every sampler that needs no distribution builds, and one
  /// that needs it builds from the distribution when that is given. Throws std::runtime_error
  /// naming the unit's scenario (and variant). (A run whose sampler needs a distribution the unit
  /// neither has nor collects is refused by run(), before any run.)
  RunEngine(std::vector<RunUnit> units, int jobs);
  ~RunEngine();
  RunEngine(const RunEngine&) = delete;
  RunEngine& operator=(const RunEngine&) = delete;

  /// Plans the collections still to do, then `runs`, on `jobs` threads; each finished run goes to
  /// every sink (RunSink::on_run) as it completes, with its detail. Returns the results in the
  /// order of `runs`, with their detail when `keep_detail` (less its paths, which the sinks saw):
  /// a plan of many runs keeps only what runs.csv holds. The first error (a run's, naming its
  /// key; a collection's) is rethrown after the workers stop.
  std::vector<RunResult> run(const std::vector<EngineRun>& runs, const std::vector<RunSink*>& sinks,
                             bool keep_detail = true);

  const RunUnit& unit(std::size_t u) const;
  /// The summary of unit u's collection when this engine ran it.
  const std::optional<CollectionSummary>& collected(std::size_t u) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rrtbench::cli
