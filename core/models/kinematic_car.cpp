#include "core/models/kinematic_car.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/models/integrator.h"

namespace rrtbench {

KinematicCar::KinematicCar(KinematicCarParams params, std::vector<Input> inputs, StepParams step)
    : params_(params), inputs_(std::move(inputs)), step_(step) {
  if (!(params_.wheelbase_m > 0.0)) throw std::invalid_argument("wheelbase must be positive");
  if (!(step_.step_s > 0.0) || step_.substeps < 1)
    throw std::invalid_argument("step must be positive with at least one substep");
  const State origin{};
  for (int i = 0; i < input_count(); ++i) {
    const State end = step_.integrator == Integrator::kExact ? exact_arc(origin, i, step_.step_s)
                                                             : integrate_rk4(origin, i);
    motion_dx_.push_back(end[0]);
    motion_dy_.push_back(end[1]);
    motion_dtheta_.push_back(end[2]);
    motion_cos_.push_back(std::cos(end[2]));
    motion_sin_.push_back(std::sin(end[2]));
  }
}

State KinematicCar::derivative(const State& x, int input) const {
  const double v = inputs_[input][0], gamma = inputs_[input][1];
  State d{};
  d[0] = v * std::cos(x[2]);
  d[1] = v * std::sin(x[2]);
  d[2] = v * std::tan(gamma) / params_.wheelbase_m;
  return d;
}

State KinematicCar::integrate_rk4(const State& x, int input) const {
  State end = rk4([&](const State& s) { return derivative(s, input); }, x, step_.step_s,
                  step_.substeps, 3);
  end[2] = wrap_angle(end[2]);
  return end;
}

State KinematicCar::exact_arc(const State& x, int input, double t) const {
  const double v = inputs_[input][0];
  const double omega = v * std::tan(inputs_[input][1]) / params_.wheelbase_m;
  State end = x;
  const double th1 = x[2] + omega * t;
  if (std::fabs(omega * t) < 1e-9) {  // straight: the arc formula would divide by ~0
    const double mid = x[2] + 0.5 * omega * t;
    end[0] += v * t * std::cos(mid);
    end[1] += v * t * std::sin(mid);
  } else {
    const double radius = v / omega;
    end[0] += radius * (std::sin(th1) - std::sin(x[2]));
    end[1] -= radius * (std::cos(th1) - std::cos(x[2]));
  }
  end[2] = wrap_angle(th1);
  return end;
}

State KinematicCar::apply(const State& x, const Motion& m, double c, double s) const {
  State end{};
  end[0] = x[0] + c * m.dx - s * m.dy;
  end[1] = x[1] + s * m.dx + c * m.dy;
  end[2] = wrap_angle(x[2] + m.dtheta);
  return end;
}

State KinematicCar::propagate(const State& x, int input) const {
  const Motion m{motion_dx_[input], motion_dy_[input], motion_dtheta_[input]};
  return apply(x, m, std::cos(x[2]), std::sin(x[2]));
}

void KinematicCar::propagate_all(const State& x, std::span<State> out) const { propagate_inputs(x, out, nullptr); }

bool KinematicCar::propagate_all_rotations(const State& x, std::span<State> out,
                                           std::span<HeadingRotation> rotations) const {
  // Within [-pi, pi], x's heading plus an input's rounds by at most an ulp of pi, so the
  // composed rotation is within a few ulps of the end heading's, far inside the World's 1e-12;
  // past it (only a start given unwrapped) the bound would grow with the heading, so none is given.
  const bool composed = std::fabs(x[2]) <= std::numbers::pi;
  propagate_inputs(x, out, composed ? rotations.data() : nullptr);
  return composed;
}

void KinematicCar::propagate_inputs(const State& x, std::span<State> out, HeadingRotation* rotations) const {
  // apply() for every input, a block at a time: the end poses are computed for the whole block
  // at once (loops the compiler vectorises, the same operations in the same order, so the same
  // doubles), and wrap_angle runs only for a heading that leaves [-pi, pi). An end heading's
  // rotation is x's composed with the input's: within a few units in the last place of its
  // cos and sin, for the collision test's exact pre-test (World::footprint_free).
  const double c = std::cos(x[2]), s = std::sin(x[2]);
  constexpr int kBlock = 64;
  double ex[kBlock], ey[kBlock], eth[kBlock];
  const int n = input_count();
  for (int start = 0; start < n; start += kBlock) {
    const int count = std::min(kBlock, n - start);
    const double* dx = &motion_dx_[static_cast<std::size_t>(start)];
    const double* dy = &motion_dy_[static_cast<std::size_t>(start)];
    const double* dth = &motion_dtheta_[static_cast<std::size_t>(start)];
    for (int k = 0; k < count; ++k) {
      ex[k] = x[0] + c * dx[k] - s * dy[k];
      ey[k] = x[1] + s * dx[k] + c * dy[k];
      eth[k] = x[2] + dth[k];
    }
    for (int k = 0; k < count; ++k) {
      const double th = eth[k];
      out[static_cast<std::size_t>(start + k)] =
          State{ex[k], ey[k], th >= -std::numbers::pi && th < std::numbers::pi ? th : wrap_angle(th)};
    }
    if (rotations == nullptr) continue;
    const double* dc = &motion_cos_[static_cast<std::size_t>(start)];
    const double* ds = &motion_sin_[static_cast<std::size_t>(start)];
    HeadingRotation* r = rotations + start;
    for (int k = 0; k < count; ++k) r[k] = {c * dc[k] - s * ds[k], s * dc[k] + c * ds[k]};
  }
}

}  // namespace rrtbench
