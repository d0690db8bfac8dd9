#pragma once
// The paper's kinematic car (eq. 1): x' = V cos(theta), y' = V sin(theta),
// theta' = V tan(gamma) / L, with (x, y) the rear-axle midpoint. Inputs are (V, gamma).
#include <vector>

#include "core/models/model.h"

namespace rrtbench {

struct KinematicCarParams {
  double wheelbase_m = 0.255;  // L, > 0
};

class KinematicCar final : public Model {
 public:
  /// inputs[i] = {speed_mps, steer_rad, unused, unused}.
  KinematicCar(KinematicCarParams params, std::vector<Input> inputs, StepParams step);

  int state_dim() const override { return 3; }
  int input_count() const override { return static_cast<int>(inputs_.size()); }
  State derivative(const State& x, int input) const override;
  State propagate(const State& x, int input) const override;
  void propagate_all(const State& x, std::span<State> out) const override;
  bool propagate_all_rotations(const State& x, std::span<State> out,
                               std::span<HeadingRotation> rotations) const override;

  /// Direct RK4 from x (no use of the motion table); the reference propagate() must match.
  State integrate_rk4(const State& x, int input) const;
  /// The exact circular arc (or straight line) after duration_s.
  State exact_arc(const State& x, int input, double duration_s) const;

 private:
  struct Motion {
    double dx, dy, dtheta;  // displacement in the body frame of the start pose
  };
  State apply(const State& x, const Motion& m, double c, double s) const;
  /// propagate_all, and the end headings' rotations when `rotations` is not null.
  void propagate_inputs(const State& x, std::span<State> out, HeadingRotation* rotations) const;

  KinematicCarParams params_;
  std::vector<Input> inputs_;
  StepParams step_;
  // The car's equations are invariant under translation and rotation of the plane, and so is
  // every Runge-Kutta step, so one step's body-frame displacement per input is computed once
  // (kept by coordinate, so propagate_all computes a block of inputs at once).
  std::vector<double> motion_dx_, motion_dy_, motion_dtheta_;
  std::vector<double> motion_cos_, motion_sin_;  // of motion_dtheta_
};

}  // namespace rrtbench
