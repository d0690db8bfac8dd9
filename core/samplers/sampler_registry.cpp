#include <algorithm>
#include <stdexcept>

#include "core/distribution.h"
#include "core/samplers/custom_joint_sampler.h"
#include "core/samplers/custom_sampler.h"
#include "core/samplers/gmm_sampler.h"
#include "core/samplers/goal_bias_sampler.h"
#include "core/samplers/halton_sampler.h"
#include "core/samplers/kde_sampler.h"
#include "core/samplers/sampler_registry.h"
#include "core/samplers/uniform_sampler.h"

namespace rrtbench {
namespace {

// The learned samplers' parameters.
SamplerParam draw_param() {
  return {.name = "draw",
          .description = "how a bin is drawn: alias (an exact O(1) alias table, the default) or "
                         "rejection (the paper's discrete rejection sampling)",
          .type = SamplerParam::Type::kText,
          .default_value = "alias",
          .check = [](const Json& v) -> std::optional<std::string> {
            const std::string& name = v.get_ref<const std::string&>();
            if (parse_draw_method(name)) return std::nullopt;
            std::string why = "\"";  // appended, not added up: GCC 12's -Wrestrict misfires on a + chain here
            why.append(name).append("\" is not alias or rejection");
            return why;
          }};
}

SamplerParam uniform_mix_param() {
  return {.name = "uniform_mix",
          .description = "probability of a U-PDF draw instead (beyond the paper; default 0, "
                         "which draws no extra random number)",
          .type = SamplerParam::Type::kNumber,
          .default_value = 0.0,
          .check = [](const Json& v) -> std::optional<std::string> {
            const double x = v.get<double>();
            if (x >= 0.0 && x <= 1.0) return std::nullopt;
            return std::to_string(x) + " is outside [0, 1]";
          }};
}

DrawMethod draw_of(const SamplerInputs& in) {
  return *parse_draw_method(in.params.at("draw").get<std::string>());
}

}  // namespace

Json SamplerSpec::resolve_params(const Json& given) const {
  if (!given.is_object()) throw std::invalid_argument("sampler " + name + ": parameters must be an object");
  Json out = Json::object();
  for (const auto& item : given.items()) {
    // (not a structured binding: clang 14, which builds the fuzz targets, cannot capture one)
    const std::string& key = item.key();
    const Json& value = item.value();
    const auto p = std::find_if(params.begin(), params.end(), [&](const SamplerParam& q) { return q.name == key; });
    if (p == params.end())
      throw std::invalid_argument("sampler " + name + " takes no parameter " + key);
    const bool type_ok = p->type == SamplerParam::Type::kNumber ? value.is_number() : value.is_string();
    if (!type_ok)
      throw std::invalid_argument("sampler " + name + ": " + key + " must be " +
                                  (p->type == SamplerParam::Type::kNumber ? "a number" : "a string") +
                                  ", found " + json_type_name(value));
    if (auto why = p->check ? p->check(value) : std::nullopt) throw std::invalid_argument("sampler " + name + ": " + key + ": " + *why);
    out[key] = value;
  }
  for (const SamplerParam& p : params)
    if (!out.contains(p.name)) out[p.name] = p.default_value;
  return out;
}

std::unique_ptr<Sampler> SamplerSpec::make(SamplerInputs inputs) const {
  if (!inputs.space) throw std::invalid_argument("sampler " + name + ": no state space");
  if (needs_distribution && !inputs.distribution)
    throw std::invalid_argument("sampler " + name + " needs a distribution (--distribution FILE)");
  if (!needs_distribution && inputs.distribution)
    throw std::invalid_argument("sampler " + name + " takes no distribution");
  inputs.params = resolve_params(inputs.params);
  return build(inputs);
}

const std::map<std::string, SamplerSpec>& builtin_samplers() {
  static const std::map<std::string, SamplerSpec> samplers = [] {
    std::map<std::string, SamplerSpec> s;
    s["uniform"] = {.name = "uniform",
                    .description = "U-PDF: uniform over the state bounds",
                    .needs_distribution = false,
                    .params = {},
                    .build = [](const SamplerInputs& in) -> std::unique_ptr<Sampler> {
                      return std::make_unique<UniformSampler>(*in.space);
                    }};
    s["goal-bias"] = {.name = "goal-bias",
                      .description = "GB-PDF: the goal with probability planner.goal_bias, else uniform",
                      .needs_distribution = false,
                      .params = {},
                      .build = [](const SamplerInputs& in) -> std::unique_ptr<Sampler> {
                        return std::make_unique<GoalBiasSampler>(*in.space, in.goal, in.goal_bias);
                      }};
    s["custom"] = {.name = "custom",
                   .description = "C-PDF: each coordinate independently from its histogram of the "
                                  "collected samples S",
                   .needs_distribution = true,
                   .params = {draw_param(), uniform_mix_param()},
                   .build = [](const SamplerInputs& in) -> std::unique_ptr<Sampler> {
                     return std::make_unique<CustomSampler>(*in.space, *in.distribution, draw_of(in),
                                                            in.params.at("uniform_mix").get<double>());
                   }};
    s["custom-joint"] = {.name = "custom-joint",
                         .description = "C*-PDF: a cell of the joint histogram of the collected samples S",
                         .needs_distribution = true,
                         .params = {draw_param(), uniform_mix_param()},
                         .build = [](const SamplerInputs& in) -> std::unique_ptr<Sampler> {
                           return std::make_unique<CustomJointSampler>(
                               *in.space, *in.distribution, draw_of(in),
                               in.params.at("uniform_mix").get<double>());
                         }};
    s["halton"] = {.name = "halton",
                   .description = "U-PDF's support by a scrambled Halton sequence (a low-discrepancy baseline; "
                                  "beyond the paper)",
                   .needs_distribution = false,
                   .params = {uniform_mix_param()},
                   .build = [](const SamplerInputs& in) -> std::unique_ptr<Sampler> {
                     return std::make_unique<HaltonSampler>(*in.space, in.params.at("uniform_mix").get<double>());
                   }};
    s["gmm"] = {.name = "gmm",
                .description = "the Gaussian mixture fitted to the collected samples S by EM, components by BIC "
                               "(beyond the paper)",
                .needs_distribution = true,
                .params = {uniform_mix_param()},
                .build = [](const SamplerInputs& in) -> std::unique_ptr<Sampler> {
                  return std::make_unique<GmmSampler>(*in.space, *in.distribution, in.params.at("uniform_mix").get<double>());
                }};
    s["kde"] = {.name = "kde",
                .description = "a Gaussian kernel density on the collected samples S, Scott's bandwidth "
                               "(beyond the paper)",
                .needs_distribution = true,
                .params = {uniform_mix_param()},
                .build = [](const SamplerInputs& in) -> std::unique_ptr<Sampler> {
                  return std::make_unique<KdeSampler>(*in.space, *in.distribution, in.params.at("uniform_mix").get<double>());
                }};
    return s;
  }();
  return samplers;
}

const SamplerSpec& sampler_spec(const std::string& name) {
  const auto& samplers = builtin_samplers();
  const auto it = samplers.find(name);
  if (it != samplers.end()) return it->second;
  std::string known;
  for (const auto& [n, spec] : samplers) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown sampler \"" + name + "\" (known: " + known + ")");
}

}  // namespace rrtbench
