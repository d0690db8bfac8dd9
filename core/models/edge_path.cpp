#include "core/models/edge_path.h"

#include <stdexcept>

#include "core/models/integrator.h"

namespace rrtbench {

std::vector<State> edge_interior(const Model& model, const StepParams& step, const State& x, int input,
                                 int segments) {
  if (segments < 1) throw std::invalid_argument("an edge needs at least one segment");
  const auto f = [&](const State& s) { return model.derivative(s, input); };
  const double duration = step.step_s / segments;
  std::vector<State> out;
  out.reserve(static_cast<std::size_t>(segments - 1));
  State at = x;  // unwrapped, as the integration runs
  for (int k = 1; k < segments; ++k) {
    at = rk4(f, at, duration, step.substeps, model.state_dim());
    State shown = at;
    shown[2] = wrap_angle(shown[2]);
    out.push_back(shown);
  }
  return out;
}

}  // namespace rrtbench
