#include "runner/sampler_choice.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "core/distribution_file.h"

namespace rrtbench::cli {
namespace {

std::string flag_of(const std::string& param) {
  std::string f = param;
  std::replace(f.begin(), f.end(), '_', '-');
  return f;
}

}  // namespace

std::vector<std::string> sampler_flags() {
  std::set<std::string> params;
  for (const auto& [name, spec] : builtin_samplers())
    for (const SamplerParam& p : spec.params) params.insert(flag_of(p.name));
  std::vector<std::string> flags = {"sampler", "distribution"};
  flags.insert(flags.end(), params.begin(), params.end());
  return flags;
}

std::vector<OptionHelp> sampler_option_help() {
  std::string names, learned;
  std::map<std::string, std::pair<const SamplerParam*, std::string>> params;  // flag -> (spec, its samplers)
  for (const auto& [name, spec] : builtin_samplers()) {
    names += (names.empty() ? "" : ", ") + name;
    if (spec.needs_distribution) learned += (learned.empty() ? "" : ", ") + name;
    for (const SamplerParam& p : spec.params) {
      auto& entry = params[flag_of(p.name)];
      entry.first = &p;
      entry.second += (entry.second.empty() ? "" : ", ") + name;
    }
  }
  std::vector<OptionHelp> out = {
      {"--sampler NAME", "the sampling distribution of x_rand: " + names + " (required; rrtbench list describes each)"},
      {"--distribution DIST.json", "the learned distribution (rrtbench collect's) of the same scenario; needed by " + learned}};
  for (const auto& [flag, entry] : params) {
    const SamplerParam& p = *entry.first;
    const std::string value = p.type == SamplerParam::Type::kNumber ? "X" : "NAME";
    out.push_back({"--" + flag + " " + value,
                   p.description + " [" + entry.second + "; default " +
                       (p.default_value.is_string() ? p.default_value.get<std::string>() : p.default_value.dump()) + "]"});
  }
  return out;
}

SamplerChoice::SamplerChoice(const Args& args, const Scenario& scenario) {
  try {
    spec_ = &sampler_spec(args.required("sampler"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  inputs_.space = &scenario.space;
  inputs_.goal = scenario.goal;
  inputs_.goal_bias = scenario.planner.goal_bias;
  // Every parameter flag given must be one of this sampler's.
  for (const std::string& flag : sampler_flags()) {
    if (flag == "sampler" || flag == "distribution" || !args.get(flag)) continue;
    const auto p = std::find_if(spec_->params.begin(), spec_->params.end(),
                                [&](const SamplerParam& q) { return flag_of(q.name) == flag; });
    if (p == spec_->params.end()) throw UsageError("sampler " + spec_->name + " takes no --" + flag);
    const std::string text = *args.get(flag);
    inputs_.params[p->name] = p->type == SamplerParam::Type::kNumber ? Json(parse_double(text, "--" + flag)) : Json(text);
  }
  if (auto file = args.get("distribution")) {
    if (!spec_->needs_distribution) throw UsageError("sampler " + spec_->name + " takes no --distribution");
    try {
      distribution_ = load_distribution_file(*file, scenario);
    } catch (const std::exception& e) {
      throw UsageError(std::string("--distribution: ") + e.what());
    }
    distribution_file_ = *file;
    inputs_.distribution = &*distribution_;
  }
  try {
    inputs_.params = spec_->resolve_params(inputs_.params);
    (void)spec_->make(inputs_);  // reports a missing or unfitting distribution before any run
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

}  // namespace rrtbench::cli
