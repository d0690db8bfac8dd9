#pragma once
// Samplers by name: what each needs (a learned distribution or not) and its own parameters, so
// nothing outside a sampler's entry knows its options. Entries in sampler_registry.cpp.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/json_reader.h"
#include "core/samplers/sampler.h"

namespace rrtbench {

struct Distribution;  // core/distribution.h

/// A sampler's own parameter. Its value is JSON: in an experiment plan as written, on the
/// command line as --NAME with '_' spelt '-' (a number for kNumber, the text for kText).
struct SamplerParam {
  enum class Type { kNumber, kText };
  std::string name;
  std::string description;  // says the default
  Type type = Type::kNumber;
  Json default_value;
  /// Why a value of the right type is invalid, or nothing when it is valid.
  std::function<std::optional<std::string>(const Json&)> check;
};

/// What a sampler is built from: facts of the problem, the learned distribution when the spec
/// needs one, and its parameters (every declared one, defaults filled in, checked).
/// `space` and `distribution` must outlive the sampler.
struct SamplerInputs {
  const StateSpace* space = nullptr;
  State goal{};
  double goal_bias = 0.05;  // the scenario's planner.goal_bias, in [0, 1]
  const Distribution* distribution = nullptr;
  Json params = Json::object();
};

struct SamplerSpec {
  std::string name;
  std::string description;
  /// Whether it draws from a learned distribution (Algorithm 1's S), which must then be given.
  bool needs_distribution = false;
  std::vector<SamplerParam> params;
  /// Throws std::invalid_argument when it cannot be built from the inputs.
  std::function<std::unique_ptr<Sampler>(const SamplerInputs&)> build;

  /// `given` with every missing parameter at its default. Throws std::invalid_argument naming
  /// the parameter for one the spec does not declare, a value of the wrong type or an invalid one.
  Json resolve_params(const Json& given) const;
  /// build() after checking what every sampler needs: a state space, and the distribution when
  /// needs_distribution (one given to a sampler that takes none is an error too). `inputs.params`
  /// is resolved first. Throws std::invalid_argument.
  std::unique_ptr<Sampler> make(SamplerInputs inputs) const;
};

/// The built-in samplers ("uniform", "goal-bias", "custom", "custom-joint"), an immutable table.
const std::map<std::string, SamplerSpec>& builtin_samplers();

/// The spec of `name`; throws std::invalid_argument naming the known samplers otherwise.
const SamplerSpec& sampler_spec(const std::string& name);

}  // namespace rrtbench
