#pragma once
// The paper's dynamic bicycle model (eq. 8-9, §2.1.2) for task 5: a car with traction on both
// tyres and linear lateral tyre forces. State (x, y, theta, Vx, Vy, r): (x, y) is the centre
// of gravity in the world frame, theta the heading, (Vx, Vy) the velocity in the body frame
// (Vx forward, Vy to the left), r the yaw rate. Input u = (F_Fx, F_Rx, gamma, C):
//   x'  = Vx cos th - Vy sin th          y' = Vx sin th + Vy cos th          th' = r
//   Vx' = (F_Rx - F_Fy sin g + F_Fx cos g) / m + Vy r
//   Vy' = (F_Ry + F_Fy cos g + F_Fx sin g) / m - Vx r
//   r'  = (b (F_Fy cos g + F_Fx sin g) - a F_Ry) / I
// with F_Fy = C_y alpha_F, F_Ry = C_y alpha_R, alpha_F = (Vy + r b) / Vx - gamma,
// alpha_R = (Vy - a r) / Vx; a = CG to rear axle, b = CG to front axle.
//
// Sign reading: the text gives C_y = -1e-3 N/rad while Table 5 lists C = 0.001; we take
// C_y = -C, so a positive slip angle gives a lateral force against it (a restoring force, as
// in any linear tyre model). With C_y = +C the tyres would push the slip further.
//
// Low-speed guard: the slip angles divide by Vx and diverge as Vx -> 0 (the linear tyre model
// holds only for rolling tyres), so every state near Vx = 0 would blow up. We divide by
// sign(Vx) * max(|Vx|, min_speed_mps), with sign(0) = +1, and clamp each slip angle to
// [-max_slip_rad, max_slip_rad] (default pi/2). Then every lateral force is bounded by
// C * (max_slip_rad + |gamma|) and every derivative and RK4 step is finite for finite states
// and inputs (the |Vx| floor alone bounds the slip angles, so a bound that never binds, 1e9,
// keeps them finite too: the clamp off). For |Vx| >= min_speed_mps and |alpha| <= max_slip_rad
// the equations are exactly eq. 9.
#include <cstddef>
#include <utility>
#include <vector>

#include "core/models/model.h"

namespace rrtbench {

/// Table 3's robot and the guard. Invariant: every field > 0 and finite.
struct DynamicBicycleParams {
  double mass_kg = 0.2891;         // m
  double inertia_kgm2 = 4.7e-3;    // I, about z
  double cg_to_rear_m = 0.14;      // a
  double cg_to_front_m = 0.115;    // b
  double min_speed_mps = 0.01;     // the |Vx| floor in the slip angles (see above)
  double max_slip_rad = 1.5707963267948966;  // the slip clamp's bound, pi/2 (see above)
};

class DynamicBicycle final : public Model {
 public:
  /// inputs[i] = {front_traction_N, rear_traction_N, steer_rad, cornering_N_per_rad}.
  DynamicBicycle(DynamicBicycleParams params, std::vector<Input> inputs, StepParams step);

  int state_dim() const override { return 6; }
  int input_count() const override { return static_cast<int>(inputs_.size()); }
  State derivative(const State& x, int input) const override;
  /// RK4 with step.substeps steps over step.step_s, theta wrapped at the end.
  State propagate(const State& x, int input) const override;
  void propagate_all(const State& x, std::span<State> out) const override;
  /// With one RK4 step per planner step (substeps 1); otherwise false.
  bool estimate_all(const State& x, std::span<State> out, std::span<double> position_error,
                    std::span<double> estimates) const override;
  void exact_position(const State& x, std::span<const double> estimates, int input, State& end) const override;

  /// propagate() over an arbitrary duration and substep count (for convergence tests).
  State integrate(const State& x, int input, double duration_s, int substeps) const;

  /// The slip angles (alpha_F, alpha_R) the derivative uses, guard included.
  std::pair<double, double> slip_angles(const State& x, int input) const;

 private:
  struct InputTerms {  // per-input constants of the derivative
    double front_x, rear_x, cos_g, sin_g, gamma, c_y;
  };
  /// terms_ as structure of arrays, for propagate_all's loops over inputs, with the two
  /// input-only products the derivative forms (front_x * cos_g, front_x * sin_g) done once.
  struct TermLanes {
    std::vector<double> gamma, c_y, cos_g, sin_g, rear_x, front_x_cos_g, front_x_sin_g;
    // The slip clamp's bound (params.max_slip_rad), read at run time: with a literal bound GCC
    // 12 vectorises the clamp as about a dozen mask instructions, with a runtime one as maxpd
    // and minpd.
    double max_slip = 0.0;
  };

  /// propagate_all for inputs first .. first + count - 1 (count <= the block size); with
  /// Estimate, estimate_all's (one RK4 step) into out, position_error and estimates.
  template <bool Estimate>
  void propagate_block(const State& x, int first, int count, State* out, double* position_error,
                       double* estimates) const;
  /// What estimate_all keeps per input for exact_position: the first RK4 step's k1 + 2 k2 in
  /// x and y, and k3's and k4's stage Vx, Vy and heading.
  enum EstimateValue { kSumX, kSumY, kVx3, kVy3, kHeading3, kVx4, kVy4, kHeading4, kEstimateValues };
  static_assert(kEstimateValues <= kPositionEstimateValues);
  /// Where value v of input 0 is in estimate_all's `estimates` (input i's is i further on).
  std::size_t estimate_column(EstimateValue v) const { return static_cast<std::size_t>(v) * inputs_.size(); }

  DynamicBicycleParams params_;
  std::vector<Input> inputs_;
  std::vector<InputTerms> terms_;
  TermLanes lanes_;
  StepParams step_;
};

}  // namespace rrtbench
