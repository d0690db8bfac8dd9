#pragma once
// The sampler a command runs, from --sampler NAME [--distribution FILE] and the sampler's own
// parameters as flags (--NAME with '_' spelt '-', e.g. --draw, --uniform-mix: whatever its spec
// declares); shared by plan and batch so both take the same flags.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/distribution.h"
#include "core/samplers/sampler_registry.h"
#include "core/scenario.h"
#include "runner/args.h"
#include "runner/command_table.h"
#include "runner/engine/engine.h"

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
  /// The sampler as the engine builds it: registry entry and resolved parameters.
  SamplerSetup setup() const { return SamplerSetup{spec_->name, spec_, inputs_.params}; }
  /// The learned distribution (--distribution), when the sampler takes one, and its file.
  const std::optional<Distribution>& distribution() const { return distribution_; }
  const std::string& distribution_file() const { return distribution_file_; }

 private:
  const SamplerSpec* spec_ = nullptr;
  std::optional<Distribution> distribution_;
  std::string distribution_file_;
  SamplerInputs inputs_;
};

}  // namespace rrtbench::cli
