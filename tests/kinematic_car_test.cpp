#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/models/kinematic_car.h"
#include "test_support.h"

namespace rrtbench {
namespace {

constexpr double kL = 0.255;
constexpr double kDeg = std::numbers::pi / 180.0;

// The paper's inputs without u1 (stop): speeds 0.05, 0.01, -0.01 by steering -45 to 45 degrees in
// steps of 5.
std::vector<Input> paper_inputs_but_stop() {
  std::vector<Input> inputs;
  for (double v : {0.05, 0.01, -0.01})
    for (int g = -45; g <= 45; g += 5) inputs.push_back({v, g * kDeg, 0, 0});
  return inputs;
}

KinematicCar car_with(std::vector<Input> inputs, StepParams step = {}) {
  return KinematicCar(KinematicCarParams{kL}, std::move(inputs), step);
}

TEST(KinematicCar, DerivativeIsEquationOne) {
  const KinematicCar car = car_with({{0.05, 30 * kDeg, 0, 0}});
  const State x{0.3, 0.4, 0.7};
  const State d = car.derivative(x, 0);
  EXPECT_DOUBLE_EQ(d[0], 0.05 * std::cos(0.7));
  EXPECT_DOUBLE_EQ(d[1], 0.05 * std::sin(0.7));
  EXPECT_DOUBLE_EQ(d[2], 0.05 * std::tan(30 * kDeg) / kL);
}

TEST(KinematicCar, ExactArcMatchesClosedForm) {
  // Left turn at full lock from the origin: a circle of radius L / tan(45 deg) = L.
  const KinematicCar car = car_with({{0.05, 45 * kDeg, 0, 0}});
  const State end = car.exact_arc(State{}, 0, 1.0);
  const double heading = 0.05 / kL;  // omega * t with tan(45 deg) = 1
  EXPECT_NEAR(end[0], kL * std::sin(heading), 1e-15);
  EXPECT_NEAR(end[1], kL * (1.0 - std::cos(heading)), 1e-15);
  EXPECT_NEAR(end[2], heading, 1e-15);
}

TEST(KinematicCar, StraightInputMovesAlongTheHeading) {
  const KinematicCar car = car_with({{-0.01, 0.0, 0, 0}});
  const State end = car.propagate(State{1.0, 0.5, std::numbers::pi / 2}, 0);
  EXPECT_NEAR(end[0], 1.0, 1e-15);
  EXPECT_NEAR(end[1], 0.49, 1e-15);
  EXPECT_NEAR(end[2], std::numbers::pi / 2, 1e-15);
}

TEST(KinematicCar, Rk4ConvergesToTheExactArc) {
  for (double gamma : {-45.0, -20.0, 5.0, 45.0}) {
    for (int substeps : {1, 4, 64}) {
      const KinematicCar car = car_with({{0.05, gamma * kDeg, 0, 0}}, {1.0, substeps, Integrator::kRk4});
      const State x{0.9, 0.6, 2.9};
      const State rk = car.integrate_rk4(x, 0);
      const State exact = car.exact_arc(x, 0, 1.0);
      // RK4's global error is O(h^4); at one step of omega*h <= 0.2 rad it is ~1e-7 m.
      const double tol = 2e-6 / std::pow(substeps, 4) + 1e-14;
      EXPECT_NEAR(rk[0], exact[0], tol) << gamma << " deg, " << substeps << " substeps";
      EXPECT_NEAR(rk[1], exact[1], tol);
      EXPECT_NEAR(angle_distance(rk[2], exact[2]), 0.0, tol);
    }
  }
}

TEST(KinematicCar, MotionTableEqualsDirectRk4FromAnyPose) {
  const std::vector<Input> inputs = paper_inputs_but_stop();
  const KinematicCar car = car_with(inputs, {0.5, 3, Integrator::kRk4});
  Rng rng(7);
  for (int k = 0; k < 200; ++k) {
    const State x{rng.uniform(0, 3), rng.uniform(0, 3), rng.uniform(-std::numbers::pi, std::numbers::pi)};
    std::vector<State> all(inputs.size());
    car.propagate_all(x, all);
    for (int i = 0; i < car.input_count(); ++i) {
      const State direct = car.integrate_rk4(x, i);
      EXPECT_NEAR(all[i][0], direct[0], 1e-12);
      EXPECT_NEAR(all[i][1], direct[1], 1e-12);
      EXPECT_NEAR(angle_distance(all[i][2], direct[2]), 0.0, 1e-12);
      EXPECT_EQ(all[i], car.propagate(x, i));
      EXPECT_GE(all[i][2], -std::numbers::pi);
      EXPECT_LT(all[i][2], std::numbers::pi);
    }
  }
}

// The rotations the collision test takes from the car: the end states are propagate_all's,
// and each end heading's cos and sin are std::cos's and std::sin's within a few units in the
// last place (World::footprint_free allows 1e-12), across the wrap at +-pi too; a start
// heading outside [-pi, pi] gets none.
TEST(KinematicCar, ComposedRotationsAreTheEndHeadingsCosAndSin) {
  const std::vector<Input> inputs = paper_inputs_but_stop();
  const KinematicCar car = car_with(inputs, {0.5, 3, Integrator::kRk4});
  Rng rng(8);
  std::vector<State> all(inputs.size()), plain(inputs.size());
  std::vector<HeadingRotation> rotations(inputs.size());
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double th = k % 10 == 0 ? (k % 20 == 0 ? 1.0 : -1.0) * (std::numbers::pi - rng.uniform(0, 1e-3))
                                  : rng.uniform(-std::numbers::pi, std::numbers::pi);
    const State x{rng.uniform(0, 3), rng.uniform(0, 3), th};
    ASSERT_TRUE(car.propagate_all_rotations(x, all, rotations));
    car.propagate_all(x, plain);
    for (int i = 0; i < car.input_count(); ++i) {
      ASSERT_EQ(all[i], plain[i]);
      worst = std::max({worst, std::fabs(rotations[i].cos - std::cos(all[i][2])),
                        std::fabs(rotations[i].sin - std::sin(all[i][2]))});
    }
  }
  EXPECT_LT(worst, 2e-15);  // 9e-16 measured: four units in the last place of 1
  EXPECT_FALSE(car.propagate_all_rotations(State{1.0, 1.0, 7.0}, all, rotations));
  car.propagate_all(State{1.0, 1.0, 7.0}, plain);
  EXPECT_EQ(all, plain);
}

TEST(KinematicCar, StopInputLeavesTheStateExactlyUnchanged) {
  const KinematicCar car = car_with({{0.0, 0.0, 0, 0}});
  const State x{0.123, 0.456, -3.0};
  EXPECT_EQ(car.propagate(x, 0), x);
}

TEST(KinematicCar, HeadingWrapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(std::numbers::pi), -std::numbers::pi);
  EXPECT_DOUBLE_EQ(wrap_angle(-std::numbers::pi), -std::numbers::pi);
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(-7.0), -7.0 + 2 * std::numbers::pi, 1e-15);
  const KinematicCar car = car_with({{0.05, 45 * kDeg, 0, 0}});
  const State end = car.propagate(State{0.5, 0.5, std::numbers::pi - 0.01}, 0);
  EXPECT_LT(end[2], 0.0);  // crossed +pi and came back as a negative angle
}

TEST(KinematicCar, Task1InputsFollowTable4Order) {
  const Scenario s = testing::load_or_die("scenarios/task1.json");
  ASSERT_EQ(s.model.inputs.size(), 58u);
  EXPECT_EQ(s.model.inputs[0][0], 0.0);  // u1: stop
  EXPECT_EQ(s.model.inputs[0][1], 0.0);
  EXPECT_DOUBLE_EQ(s.model.inputs[1][0], 0.05);  // u2 = {0.05, -45}
  EXPECT_NEAR(s.model.inputs[1][1], -45 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(s.model.inputs[24][0], 0.01);  // u25 = {0.01, -25}
  EXPECT_NEAR(s.model.inputs[24][1], -25 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(s.model.inputs[57][0], -0.01);  // u58 = {-0.01, 45}
  EXPECT_NEAR(s.model.inputs[57][1], 45 * kDeg, 1e-15);
}

}  // namespace
}  // namespace rrtbench
