#include "runner/sampler_choice.h"

#include <stdexcept>

namespace rrtbench::cli {

SamplerChoice::SamplerChoice(const Args& args, const Scenario& scenario)
    : registry_(builtin_samplers()), name_(args.required("sampler")) {
  const auto it = registry_.find(name_);
  if (it == registry_.end()) {
    std::string known;
    for (const auto& [name, s] : registry_) known += (known.empty() ? "" : ", ") + name;
    throw UsageError("unknown sampler \"" + name_ + "\" (known: " + known + ")");
  }
  spec_ = &it->second;
  context_ = SamplerContext{&scenario.space, scenario.goal, scenario.planner.goal_bias};
  if (auto file = args.get("distribution")) {
    try {
      distribution_ = load_distribution_file(*file, scenario);
    } catch (const std::exception& e) {
      throw UsageError(std::string("--distribution: ") + e.what());
    }
    distribution_file_ = *file;
    context_.distribution = &*distribution_;
  }
  if (auto draw = args.get("draw")) {
    if (*draw == "alias")
      context_.draw = DrawMethod::kAlias;
    else if (*draw == "rejection")
      context_.draw = DrawMethod::kRejection;
    else
      throw UsageError("--draw: \"" + *draw + "\" is not alias or rejection");
  }
  if (auto mix = args.get("uniform-mix")) {
    context_.uniform_mix = parse_double(*mix, "--uniform-mix");
    if (!(context_.uniform_mix >= 0.0 && context_.uniform_mix <= 1.0))
      throw UsageError("--uniform-mix: " + *mix + " is outside [0, 1]");
  }
  // Build one now so a missing or unexpected distribution is reported before any run.
  try {
    (void)spec_->build(context_);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const bool uses_distribution = name_.rfind("custom", 0) == 0;
  if (!uses_distribution && (distribution_ || args.get("draw") || args.get("uniform-mix")))
    throw UsageError("sampler " + name_ + " takes no --distribution, --draw or --uniform-mix");
}

std::unique_ptr<Sampler> SamplerChoice::build() const { return spec_->build(context_); }

void SamplerChoice::annotate(RunRecord& record) const {
  record.sampler = name_;
  if (!distribution_) return;
  record.distribution = distribution_file_;
  record.draw = context_.draw == DrawMethod::kAlias ? "alias" : "rejection";
  record.uniform_mix = context_.uniform_mix;
}

}  // namespace rrtbench::cli
