#pragma once
// What `plan` runs, from its flags: --scenario F --sampler NAME [sampler flags] [--start ...]
// [--seed N] [--max-iterations N]. Shared by `rrtbench plan` and `rrtbench-ompl plan`, so both
// read the same arguments the same way and write the same record.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/record.h"
#include "core/scenario.h"
#include "runner/args.h"
#include "runner/sampler_choice.h"

namespace rrtbench::cli {

/// The flags PlanRequest reads.
std::vector<std::string> plan_request_flags();

class PlanRequest {
 public:
  /// Throws UsageError for a bad scenario, sampler, seed, iteration budget or start.
  explicit PlanRequest(const Args& args);
  PlanRequest(const PlanRequest&) = delete;
  PlanRequest& operator=(const PlanRequest&) = delete;

  const Scenario& scenario() const { return scenario_; }
  const Problem& problem() const { return problem_; }
  std::uint64_t seed() const { return seed_; }
  const SamplerChoice& sampler() const { return *sampler_; }
  /// The record of a run of this request that produced `result`.
  RunRecord record(const PlanResult& result) const;

 private:
  Scenario scenario_;
  ScenarioSetup setup_;
  Problem problem_;
  std::uint64_t seed_ = 1;
  std::unique_ptr<SamplerChoice> sampler_;  // refers to scenario_, so built after it
};

}  // namespace rrtbench::cli
