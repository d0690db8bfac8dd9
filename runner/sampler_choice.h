#pragma once
// The sampler a command runs, from --sampler NAME [--distribution FILE] [--draw alias|rejection]
// [--uniform-mix LAMBDA]; shared by plan and batch so both take the same flags.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/distribution.h"
#include "core/record.h"
#include "core/samplers/sampler.h"
#include "core/scenario.h"
#include "runner/args.h"

namespace rrtbench::cli {

inline const std::vector<std::string> kSamplerFlags = {"sampler", "distribution", "draw",
                                                       "uniform-mix"};

class SamplerChoice {
 public:
  /// Throws UsageError for an unknown sampler, a bad --draw or --uniform-mix, a distribution
  /// given to a sampler that takes none or missing for one that needs it, and a distribution
  /// file that cannot be read or was written for another scenario.
  SamplerChoice(const Args& args, const Scenario& scenario);
  SamplerChoice(const SamplerChoice&) = delete;
  SamplerChoice& operator=(const SamplerChoice&) = delete;

  const std::string& name() const { return name_; }
  /// A new sampler for one worker; the choice must outlive it.
  std::unique_ptr<Sampler> build() const;
  /// What a record must carry so `plan` can replay it.
  void annotate(RunRecord& record) const;

 private:
  std::map<std::string, SamplerSpec> registry_;
  std::string name_;
  const SamplerSpec* spec_ = nullptr;
  std::optional<Distribution> distribution_;
  std::string distribution_file_;
  SamplerContext context_;
};

}  // namespace rrtbench::cli
