#pragma once
// What `plan` runs, from its flags: --scenario F [--planner NAME] --sampler NAME [sampler flags]
// [--start ...] [--seed N] [--max-iterations N] [--time-limit S]: one unit and one run for the
// engine (runner/engine/engine.h). Shared by `rrtbench plan` and `rrtbench-ompl plan`, so both
// read the same arguments the same way and write the same record.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/planning/planner_registry.h"
#include "core/scenario.h"
#include "runner/args.h"
#include "runner/engine/engine.h"
#include "runner/sampler_choice.h"

namespace rrtbench::cli {

/// The flags PlanRequest reads.
std::vector<std::string> plan_request_flags();

/// The planner a command runs on a scenario: the spec by name (default "rrt"), checked against
/// the scenario (a planner that needs /planner/NAME must find it), with that section. Throws
/// UsageError.
PlannerSetup planner_for(const std::string& name, const Scenario& scenario);

/// Throws UsageError when runs of `planner` cannot be keyed by `sampler` (planner_runs_sampler:
/// a planner that draws with its own generators runs with uniform only).
void check_planner_takes_sampler(const PlannerSetup& planner, const SamplerSetup& sampler);

class PlanRequest {
 public:
  /// Throws UsageError for a bad scenario, planner, sampler, seed, iteration budget or start.
  explicit PlanRequest(const Args& args);
  PlanRequest(const PlanRequest&) = delete;
  PlanRequest& operator=(const PlanRequest&) = delete;

  const Scenario& scenario() const { return scenario_; }
  const PlannerSetup& planner() const { return planner_; }
  const SamplerChoice& sampler() const { return *sampler_; }
  std::uint64_t seed() const { return seed_; }
  /// The request as the engine runs it: one unit (the scenario, --start, the planner and the
  /// sampler with its distribution) and its one run (query -1, trial -1, --seed).
  RunUnit unit() const;
  EngineRun run() const;

 private:
  Scenario scenario_;
  PlannerSetup planner_;
  std::optional<State> start_;
  std::uint64_t seed_ = 1;
  std::unique_ptr<SamplerChoice> sampler_;  // refers to scenario_, so built after it
};

}  // namespace rrtbench::cli
