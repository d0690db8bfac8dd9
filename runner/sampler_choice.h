#pragma once
// The sampler a command runs, from --sampler NAME [--distribution FILE] and the sampler's own
// parameters as flags (--NAME with '_' spelt '-', e.g. --draw, --uniform-mix: whatever its spec
// declares); shared by plan and batch so both take the same flags.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/distribution.h"
#include "core/record.h"
#include "core/samplers/sampler_registry.h"
#include "core/scenario.h"
#include "runner/args.h"
#include "runner/command_table.h"

namespace rrtbench::cli {

/// --sampler, --distribution and every registered sampler parameter's flag.
std::vector<std::string> sampler_flags();
/// The same flags as --help lists them, from the registry: each parameter with the samplers that
/// take it and its default.
std::vector<OptionHelp> sampler_option_help();

class SamplerChoice {
 public:
  /// Throws UsageError for an unknown sampler, a parameter flag the sampler does not declare or
  /// an invalid value, a distribution given to a sampler that takes none or missing for one that
  /// needs it, and a distribution file that cannot be read or was written for another scenario.
  SamplerChoice(const Args& args, const Scenario& scenario);
  SamplerChoice(const SamplerChoice&) = delete;
  SamplerChoice& operator=(const SamplerChoice&) = delete;

  const std::string& name() const { return spec_->name; }
  /// A new sampler for one worker; the choice must outlive it.
  std::unique_ptr<Sampler> build() const;
  /// What a record must carry so `plan` can replay it.
  void annotate(RunRecord& record) const;

 private:
  const SamplerSpec* spec_ = nullptr;
  std::optional<Distribution> distribution_;
  std::string distribution_file_;
  SamplerInputs inputs_;
};

}  // namespace rrtbench::cli
