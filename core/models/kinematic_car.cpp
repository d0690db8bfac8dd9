#include "core/models/kinematic_car.h"

#include <cmath>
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
    motions_.push_back({end[0], end[1], end[2]});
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
  return apply(x, motions_[input], std::cos(x[2]), std::sin(x[2]));
}

void KinematicCar::propagate_all(const State& x, std::span<State> out) const {
  const double c = std::cos(x[2]), s = std::sin(x[2]);
  for (std::size_t i = 0; i < motions_.size(); ++i) out[i] = apply(x, motions_[i], c, s);
}

}  // namespace rrtbench
