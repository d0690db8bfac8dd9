#pragma once
// What `plan` runs, from its flags: --scenario F [--planner NAME] --sampler NAME [sampler flags]
// [--start ...] [--seed N] [--max-iterations N]. Shared by `rrtbench plan` and
// `rrtbench-ompl plan`, so both read the same arguments the same way and write the same record.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/planning/planner_registry.h"
#include "core/record.h"
#include "core/seeding.h"
#include "core/scenario.h"
#include "runner/args.h"
#include "runner/sampler_choice.h"

namespace rrtbench::cli {

/// The flags PlanRequest reads.
std::vector<std::string> plan_request_flags();

/// The planner a command runs on a scenario: the spec by name (default "rrt"), checked against
/// the scenario (a planner that needs /planner/NAME must find it). Throws UsageError.
const PlannerSpec& planner_for(const std::string& name, const Scenario& scenario);

/// The record of one run: its planner and scenario, the sampler's options, and the metrics of
/// (problem, tree, outcome). `problem` is the one the run planned (its goal is the record's).
RunRecord make_record(const PlannerSpec& planner, const Scenario& scenario, const SamplerChoice& sampler,
                      const Problem& problem, std::uint64_t seed, const State& start, const PlanOutcome& outcome,
                      const Tree& tree);

class PlanRequest {
 public:
  /// Throws UsageError for a bad scenario, planner, sampler, seed, iteration budget or start.
  explicit PlanRequest(const Args& args);
  PlanRequest(const PlanRequest&) = delete;
  PlanRequest& operator=(const PlanRequest&) = delete;

  const Scenario& scenario() const { return scenario_; }
  const Problem& problem() const { return problem_; }
  const PlannerSpec& planner() const { return *planner_; }
  std::uint64_t seed() const { return seed_; }
  const SamplerChoice& sampler() const { return *sampler_; }
  /// A new planner of this request.
  std::unique_ptr<Planner> build_planner() const;
  /// The record of a run of this request that produced `outcome` and `tree`.
  RunRecord record(const PlanOutcome& outcome, const Tree& tree) const;

 private:
  Scenario scenario_;
  ScenarioSetup setup_;
  Problem problem_;
  const PlannerSpec* planner_ = nullptr;
  std::uint64_t seed_ = 1;
  std::unique_ptr<SamplerChoice> sampler_;  // refers to scenario_, so built after it
};

}  // namespace rrtbench::cli
