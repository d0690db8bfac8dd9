#pragma once
// The model interface the planner sees, and the registry entry through which a scenario file
// names a model. Adding a model means one class and one entry in model_registry.cpp.
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <optional>
#include <string>
#include <vector>

#include "core/state.h"

namespace rrtbench {

/// One discrete control input, in SI units and radians, fields in the model's declared order.
using Input = std::array<double, 4>;

enum class Integrator { kRk4, kExact };

/// How one planner step is integrated.
/// Invariants: step_s > 0; substeps >= 1 (RK4 steps per planner step, MSL's
/// PlannerDeltaT / ModelDeltaT).
struct StepParams {
  double step_s = 1.0;
  int substeps = 1;
  Integrator integrator = Integrator::kRk4;
};

/// How many doubles per input a model's estimate_all may leave for exact_position.
inline constexpr int kPositionEstimateValues = 8;

class Model {
 public:
  virtual ~Model() = default;
  virtual int state_dim() const = 0;
  virtual int input_count() const = 0;
  /// The state transition equation f(x, u_i).
  virtual State derivative(const State& x, int input) const = 0;
  /// The end state of one planner step from x under input i; angles wrapped to [-pi, pi).
  virtual State propagate(const State& x, int input) const = 0;
  /// propagate() for every input, in input order; out.size() >= input_count().
  /// The planner's hot path: must not allocate.
  virtual void propagate_all(const State& x, std::span<State> out) const = 0;
  /// propagate_all, and, from a model that composes each end heading's rotation from x's and
  /// its input's without calling cos and sin, the rotation of every out[i][2] within a few
  /// units in the last place: then true (rotations.size() >= input_count()). By default
  /// false, and `rotations` is left as it is. Must not allocate.
  virtual bool propagate_all_rotations(const State& x, std::span<State> out,
                                       std::span<HeadingRotation> /*rotations*/) const {
    propagate_all(x, out);
    return false;
  }
  /// For a model whose end positions cost most of a propagation (libm's cos and sin), so that
  /// select_input need only make exact the few candidates that can win: propagate_all's end
  /// states with every coordinate but x and y (0 and 1) exactly propagate()'s, and x and y
  /// each within position_error[i] of propagate()'s (+inf or NaN: no bound). `estimates`
  /// keeps what exact_position needs, in the model's own layout. By default false, and nothing
  /// is written. out and position_error hold at least input_count() entries, estimates
  /// kPositionEstimateValues times that. Must not allocate.
  virtual bool estimate_all(const State& /*x*/, std::span<State> /*out*/, std::span<double> /*position_error*/,
                            std::span<double> /*estimates*/) const {
    return false;
  }
  /// Sets end's x and y to propagate(x, input)'s, from the estimates that estimate_all(x, ...)
  /// wrote with end. Called only after estimate_all returned true.
  virtual void exact_position(const State& /*x*/, std::span<const double> /*estimates*/, int /*input*/,
                              State& /*end*/) const {}
};

/// What a scenario file says about its model, after unit conversion.
struct ModelConfig {
  std::string type;
  std::map<std::string, double> params;  // by the names the registry entry declares
  std::vector<Input> inputs;
  StepParams step;
};

struct ParamSpec {
  std::string name;         // with its unit, e.g. "wheelbase_m"
  std::string description;
  bool must_be_positive = true;
  /// Set: the file may leave the parameter out, and then it has this value.
  std::optional<double> default_value = std::nullopt;
};

struct InputFieldSpec {
  std::string name;  // with its unit as the file writes it, e.g. "steer_deg"
  double to_si = 1.0;  // factor from the file's unit to the model's (degrees -> radians)
};

struct ModelSpec {
  std::string type;
  std::string description;
  std::vector<std::string> state_names;  // with units, in state order
  std::vector<bool> state_is_angle;
  std::vector<ParamSpec> params;
  std::vector<InputFieldSpec> input_fields;
  bool has_closed_form = false;  // whether integrator "exact" is available
  std::function<std::unique_ptr<Model>(const ModelConfig&)> build;
};

/// The built-in models, by type name.
std::map<std::string, ModelSpec> builtin_models();

}  // namespace rrtbench
