#include "core/models/dynamic_bicycle.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "core/models/integrator.h"

namespace rrtbench {
namespace {
constexpr double kMaxSlip = std::numbers::pi / 2;

bool positive_finite(double v) { return v > 0.0 && std::isfinite(v); }
}  // namespace

DynamicBicycle::DynamicBicycle(DynamicBicycleParams params, std::vector<Input> inputs,
                               StepParams step)
    : params_(params), inputs_(std::move(inputs)), step_(step) {
  if (!positive_finite(params_.mass_kg) || !positive_finite(params_.inertia_kgm2) ||
      !positive_finite(params_.cg_to_rear_m) || !positive_finite(params_.cg_to_front_m) ||
      !positive_finite(params_.min_speed_mps))
    throw std::invalid_argument("dynamic bicycle parameters must be positive and finite");
  if (!(step_.step_s > 0.0) || step_.substeps < 1)
    throw std::invalid_argument("step must be positive with at least one substep");
  if (step_.integrator != Integrator::kRk4)
    throw std::invalid_argument("the dynamic bicycle has no closed form: use rk4");
  terms_.reserve(inputs_.size());
  for (const Input& u : inputs_)
    terms_.push_back({u[0], u[1], std::cos(u[2]), std::sin(u[2]), u[2], -u[3]});
}

std::pair<double, double> DynamicBicycle::slip_angles(const State& x, int input) const {
  const double vx = x[3], vy = x[4], r = x[5];
  const double vx_guarded =
      (vx < 0.0 ? -1.0 : 1.0) * std::max(std::fabs(vx), params_.min_speed_mps);
  const double alpha_f = (vy + r * params_.cg_to_front_m) / vx_guarded - terms_[input].gamma;
  const double alpha_r = (vy - params_.cg_to_rear_m * r) / vx_guarded;
  return {std::clamp(alpha_f, -kMaxSlip, kMaxSlip), std::clamp(alpha_r, -kMaxSlip, kMaxSlip)};
}

State DynamicBicycle::derivative(const State& x, int input) const {
  const InputTerms& u = terms_[input];
  const auto [alpha_f, alpha_r] = slip_angles(x, input);
  const double f_fy = u.c_y * alpha_f, f_ry = u.c_y * alpha_r;
  const double vx = x[3], vy = x[4], r = x[5];
  const double c = std::cos(x[2]), s = std::sin(x[2]);
  const double front_lateral = f_fy * u.cos_g + u.front_x * u.sin_g;  // front force along body y
  State d{};
  d[0] = vx * c - vy * s;
  d[1] = vx * s + vy * c;
  d[2] = r;
  d[3] = (u.rear_x - f_fy * u.sin_g + u.front_x * u.cos_g) / params_.mass_kg + vy * r;
  d[4] = (f_ry + front_lateral) / params_.mass_kg - vx * r;
  d[5] = (params_.cg_to_front_m * front_lateral - params_.cg_to_rear_m * f_ry) /
         params_.inertia_kgm2;
  return d;
}

State DynamicBicycle::integrate(const State& x, int input, double duration_s,
                                int substeps) const {
  State end = rk4([&](const State& s) { return derivative(s, input); }, x, duration_s,
                  substeps, 6);
  end[2] = wrap_angle(end[2]);
  return end;
}

State DynamicBicycle::propagate(const State& x, int input) const {
  return integrate(x, input, step_.step_s, step_.substeps);
}

void DynamicBicycle::propagate_all(const State& x, std::span<State> out) const {
  const int n = input_count();
  for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = propagate(x, i);
}

}  // namespace rrtbench
