#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <new>
#include <numbers>
#include <sstream>
#include <string>
#include <tuple>

#include "core/metric.h"
#include "core/models/dynamic_bicycle.h"
#include "core/nearest.h"
#include "core/nearest_kdtree.h"
#include "core/samplers/sampler_registry.h"
#include "core/planning/rrt.h"
#include "core/planning/select_input.h"
#include "test_support.h"

#include "allocation_counter.h"

namespace rrtbench {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kMass = 0.2891;

DynamicBicycle bicycle(std::vector<Input> inputs, StepParams step = {0.5, 1, Integrator::kRk4}) {
  return DynamicBicycle(DynamicBicycleParams{}, std::move(inputs), step);
}

std::vector<Input> task5_inputs() { return testing::load_or_die("scenarios/task5.json").model.inputs; }

bool all_finite(const State& s) {
  for (double v : s)
    if (!std::isfinite(v)) return false;
  return true;
}

double coordinate_error(const State& a, const State& b, int k) {
  return k == 2 ? angle_distance(a[k], b[k]) : std::fabs(a[k] - b[k]);
}

TEST(DynamicBicycle, ParamsDefaultToTable3) {
  const DynamicBicycleParams p;
  EXPECT_EQ(p.mass_kg, 0.2891);
  EXPECT_EQ(p.inertia_kgm2, 4.7e-3);
  EXPECT_EQ(p.cg_to_rear_m, 0.14);
  EXPECT_EQ(p.cg_to_front_m, 0.115);
  const auto models = builtin_models();
  const ModelSpec& spec = models.at("dynamic_bicycle");
  EXPECT_FALSE(spec.has_closed_form);
  EXPECT_EQ(spec.state_names, (std::vector<std::string>{"x_m", "y_m", "theta_rad", "vx_mps", "vy_mps", "r_radps"}));
  EXPECT_THROW(bicycle({{0, 0, 0, 0.001}}, {0.5, 1, Integrator::kExact}), std::invalid_argument);
  EXPECT_THROW(DynamicBicycle({.min_speed_mps = 0.0}, {{0, 0, 0, 0.001}}, {0.5, 1, Integrator::kRk4}),
               std::invalid_argument);
}

// With no traction, no steering and no sideslip or yaw, both slip angles are 0, so no force
// acts: the car coasts along its heading at constant Vx (exact, since RK4 integrates a
// constant derivative exactly).
TEST(DynamicBicycle, StopInputCoastsStraightAtConstantSpeed) {
  const DynamicBicycle car = bicycle({{0.0, 0.0, 0.0, 0.001}});
  for (double vx : {0.4, 0.05, -0.1, 0.0}) {
    const State x{0.3, 1.1, 0.7, vx, 0.0, 0.0};
    const State d = car.derivative(x, 0);
    EXPECT_EQ(d[3], 0.0);
    EXPECT_EQ(d[4], 0.0);
    EXPECT_EQ(d[5], 0.0);
    const State end = car.propagate(x, 0);
    EXPECT_NEAR(end[0], 0.3 + vx * 0.5 * std::cos(0.7), 1e-15) << vx;
    EXPECT_NEAR(end[1], 1.1 + vx * 0.5 * std::sin(0.7), 1e-15);
    EXPECT_EQ(end[2], 0.7);
    EXPECT_EQ(end[3], vx);
    EXPECT_EQ(end[4], 0.0);
    EXPECT_EQ(end[5], 0.0);
  }
}

// Equal traction straight ahead from Vy = r = 0: no slip, so no lateral force, and
// Vx' = (F_front + F_rear) / m is constant; RK4 integrates the resulting quadratic
// x(t) = x0 + (Vx t + a t^2 / 2) cos(theta) exactly.
TEST(DynamicBicycle, EqualTractionStraightAheadAcceleratesAtForceOverMass) {
  const DynamicBicycle car = bicycle({{0.005, 0.005, 0.0, 0.001}, {-0.001, -0.001, 0.0, 0.001}});
  for (int i : {0, 1}) {
    const double force = i == 0 ? 0.01 : -0.002, accel = force / kMass;
    const State x{0.6, 0.3, kPi / 2, 0.4, 0.0, 0.0};
    const State d = car.derivative(x, i);
    EXPECT_EQ(d[3], accel);
    EXPECT_EQ(d[4], 0.0);
    EXPECT_EQ(d[5], 0.0);
    const State end = car.propagate(x, i);
    const double t = 0.5, travel = 0.4 * t + 0.5 * accel * t * t;
    EXPECT_NEAR(end[3], 0.4 + accel * t, 1e-15);
    EXPECT_NEAR(end[0], 0.6 + travel * std::cos(kPi / 2), 1e-15);
    EXPECT_NEAR(end[1], 0.3 + travel, 1e-15);
    EXPECT_EQ(end[2], kPi / 2);
    EXPECT_EQ(end[4], 0.0);
    EXPECT_EQ(end[5], 0.0);
  }
}

// A general state, worked out by hand from eq. 9 with C_y = -C:
//   alpha_F = (0.05 + 0.1 * 0.115) / 0.35 - 20 deg = -0.17335156468458016
//   alpha_R = (0.05 - 0.14 * 0.1) / 0.35          =  0.10285714285714287
//   F_Fy = -0.001 alpha_F = 1.7335156468458016e-4 N, F_Ry = -0.001 alpha_R = -1.0285714e-4 N.
TEST(DynamicBicycle, DerivativeByHandForAGeneralState) {
  const DynamicBicycle car = bicycle({{0.005, 0.003, 20 * kDeg, 0.001}});
  const State x{0.3, 1.2, 0.8, 0.35, 0.05, 0.1};
  const auto [alpha_f, alpha_r] = car.slip_angles(x, 0);
  EXPECT_NEAR(alpha_f, -0.17335156468458016, 1e-15);
  EXPECT_NEAR(alpha_r, 0.10285714285714287, 1e-15);
  const State d = car.derivative(x, 0);
  EXPECT_NEAR(d[0], 0.2079795437265317, 1e-15);
  EXPECT_NEAR(d[1], 0.28590996728219126, 1e-15);
  EXPECT_EQ(d[2], 0.1);
  EXPECT_NEAR(d[3], 0.03142398262514837, 1e-15);
  EXPECT_NEAR(d[4], -0.028877064130380516, 1e-15);
  EXPECT_NEAR(d[5], 0.04889250187614372, 1e-15);
}

// Restoring sign: sideslip to the left (Vy > 0) gives the rear tyre a force to the right.
TEST(DynamicBicycle, LateralTyreForceOpposesTheSlip) {
  const DynamicBicycle car = bicycle({{0.0, 0.0, 0.0, 0.001}});
  const State x{0.6, 1.0, kPi / 2, 0.4, 0.05, 0.0};
  const State d = car.derivative(x, 0);
  // F_Fy = F_Ry = -0.001 * 0.05 / 0.4; Vy' = (F_Ry + F_Fy) / m < 0.
  EXPECT_NEAR(d[4], 2 * -0.001 * 0.125 / kMass, 1e-15);
  // r' = (b F_Fy - a F_Ry) / I = (0.115 - 0.14) F / I > 0 with F < 0.
  EXPECT_NEAR(d[5], (0.115 - 0.14) * (-0.001 * 0.125) / 4.7e-3, 1e-15);
}

TEST(DynamicBicycle, SlipAnglesAreGuardedNearZeroSpeed) {
  const DynamicBicycle car = bicycle({{0.0, 0.0, 10 * kDeg, 0.001}});
  // |Vx| below min_speed_mps (0.01) divides by +-0.01, with sign(0) = +.
  auto [f, r] = car.slip_angles(State{0, 0, 0, 0.001, 0.002, 0.0}, 0);
  EXPECT_NEAR(r, 0.2, 1e-15);
  EXPECT_NEAR(f, 0.2 - 10 * kDeg, 1e-15);
  std::tie(f, r) = car.slip_angles(State{0, 0, 0, 0.0, 0.002, 0.0}, 0);
  EXPECT_NEAR(r, 0.2, 1e-15);
  std::tie(f, r) = car.slip_angles(State{0, 0, 0, -0.0, 0.002, 0.0}, 0);
  EXPECT_NEAR(r, 0.2, 1e-15);
  std::tie(f, r) = car.slip_angles(State{0, 0, 0, -1e-12, 0.002, 0.0}, 0);
  EXPECT_NEAR(r, -0.2, 1e-15);
  // Large ratios are clamped to +-pi/2.
  std::tie(f, r) = car.slip_angles(State{0, 0, 0, 0.0, 0.5, 0.0}, 0);
  EXPECT_EQ(r, kPi / 2);
  EXPECT_EQ(f, kPi / 2);
  std::tie(f, r) = car.slip_angles(State{0, 0, 0, -1e-12, 0.5, 0.0}, 0);
  EXPECT_EQ(r, -kPi / 2);
  EXPECT_EQ(f, -kPi / 2);
  // Above the floor and the clamp the guard changes nothing.
  std::tie(f, r) = car.slip_angles(State{0, 0, 0, 0.2, 0.01, 0.3}, 0);
  EXPECT_NEAR(r, (0.01 - 0.14 * 0.3) / 0.2, 1e-15);
  EXPECT_NEAR(f, (0.01 + 0.115 * 0.3) / 0.2 - 10 * kDeg, 1e-15);
}

// The clamp is not in eq. 9: max_slip_rad sets its bound, and a bound that never binds turns it
// off; every state stays finite without it (the |Vx| floor bounds the slip angles), and
// propagate_all still equals propagate.
TEST(DynamicBicycle, TheSlipClampsBoundIsAParameterAndTheClampCanBeOff) {
  DynamicBicycleParams off;
  off.max_slip_rad = 1e9;
  const std::vector<Input> inputs = task5_inputs();
  const DynamicBicycle unclamped(off, inputs, {0.5, 1, Integrator::kRk4});
  const DynamicBicycle clamped = bicycle(inputs);
  const State slow{0.6, 2.5, kPi / 2, 0.0, 0.5, 0.0};
  auto [f, r] = unclamped.slip_angles(slow, 0);
  EXPECT_NEAR(r, 50.0, 1e-12);  // 0.5 / 0.01, where the clamp would give pi/2
  EXPECT_NEAR(f, 50.0, 1e-12);
  std::vector<State> all(inputs.size());
  unclamped.propagate_all(slow, all);
  int differ = 0;
  for (int i = 0; i < unclamped.input_count(); ++i) {
    EXPECT_TRUE(all_finite(all[static_cast<std::size_t>(i)])) << i;
    EXPECT_EQ(all[static_cast<std::size_t>(i)], unclamped.propagate(slow, i)) << i;
    differ += all[static_cast<std::size_t>(i)] != clamped.propagate(slow, i);
  }
  EXPECT_EQ(differ, unclamped.input_count());
  // A scenario may set it; without it the bound is pi/2, and it must be positive.
  EXPECT_EQ(testing::load_or_die("scenarios/task5.json").model.params.at("max_slip_rad"), kPi / 2);
  std::string text = testing::read_source_file("scenarios/task5.json");
  const std::string anchor = "\"min_speed_mps\": 0.01";
  text.replace(text.find(anchor), anchor.size(), anchor + ", \"max_slip_rad\": -1");
  const ScenarioLoad bad = load_scenario_text(text, "t5.json");
  ASSERT_FALSE(bad.scenario);
  EXPECT_NE(diagnostics_text(bad.diagnostics).find("/model/params/max_slip_rad: must be > 0"), std::string::npos)
      << diagnostics_text(bad.diagnostics);
}

TEST(DynamicBicycle, EveryTask5InputStaysFiniteAtTheSpeedExtremes) {
  const std::vector<Input> inputs = task5_inputs();
  const DynamicBicycle car = bicycle(inputs);
  std::vector<State> all(inputs.size());
  int cases = 0;
  for (double vx : {0.0, +1e-12, -1e-12, -0.1, 0.5})
    for (double vy : {-0.1, 0.0, 0.5})
      for (double r : {-0.5, 0.0, 0.5})
        for (double th : {-kPi, -1.0, kPi / 2, 3.0}) {
          const State x{0.6, 2.5, th, vx, vy, r};
          car.propagate_all(x, all);
          for (int i = 0; i < car.input_count(); ++i) {
            ++cases;
            ASSERT_TRUE(all_finite(car.derivative(x, i))) << "vx " << vx << " vy " << vy << " r " << r << " input " << i;
            ASSERT_TRUE(all_finite(all[i])) << "vx " << vx << " vy " << vy << " r " << r << " input " << i;
            ASSERT_EQ(all[i], car.propagate(x, i));
            ASSERT_GE(all[i][2], -kPi);
            ASSERT_LT(all[i][2], kPi);
          }
        }
  EXPECT_EQ(cases, 5 * 3 * 3 * 4 * 58);
}

// Measured against 4096 substeps over the 0.5 s planner step, all 58 inputs, four states with
// unclamped slip angles: max error 5.1e-6 with one RK4 step, 1.9e-8 with four (the ratio 270
// is RK4's 4^4 = 256). The tolerances are about four times those maxima: 2e-5 m is 0.01 % of
// a 0.2 m step, far inside any goal tolerance, and the 4-substep bound is 2e-5 / 256.
TEST(DynamicBicycle, Rk4ConvergesAtFourthOrder) {
  const std::vector<Input> inputs = task5_inputs();
  const DynamicBicycle car = bicycle(inputs);
  const State states[] = {{0.6, 0.3, kPi / 2, 0.4, 0.0, 0.0},
                          {0.5, 2.0, 1.2, 0.45, 0.08, -0.3},
                          {0.8, 3.5, 2.0, 0.3, -0.05, 0.4},
                          {0.8, 3.5, -3.0, 0.12, 0.02, 0.45}};
  double max1 = 0.0, max4 = 0.0;
  for (const State& x : states) {
    for (int i = 0; i < car.input_count(); ++i) {
      const State ref = car.integrate(x, i, 0.5, 4096);
      const State one = car.integrate(x, i, 0.5, 1), four = car.integrate(x, i, 0.5, 4);
      EXPECT_EQ(one, car.propagate(x, i));
      for (int k = 0; k < 6; ++k) {
        max1 = std::max(max1, coordinate_error(one, ref, k));
        max4 = std::max(max4, coordinate_error(four, ref, k));
      }
    }
  }
  EXPECT_LT(max1, 2e-5);
  EXPECT_LT(max4, 2e-5 / 256);
  EXPECT_GT(max1 / max4, 100.0);  // fourth order: 256 in the limit
}

TEST(DynamicBicycle, PropagateAllAllocatesNothing) {
  const DynamicBicycle car = bicycle(task5_inputs(), {0.5, 4, Integrator::kRk4});
  std::vector<State> all(58);
  const long before = testing::allocation_count();
  for (int k = 0; k < 100; ++k) car.propagate_all(State{0.6, 1.0, 1.5, 0.4, 0.01 * k, 0.0}, all);
  EXPECT_EQ(testing::allocation_count() - before, 0);
}

// propagate_all shares work between inputs and integrates them side by side
// (dynamic_bicycle.cpp), yet every output must be propagate(x, i)'s, bit for bit (-0.0
// included): the planner's runs are hashed. States: uniform over task 5's bounds and three
// times wider, Vx at and around 0 and the min_speed_mps floor, yaw rates that clamp the slip
// angles, headings at and next to +-pi (so the end wraps both ways), and the zero states.
// Models: task 5's inputs with 1 substep (the task) and 3 (later substeps start from
// per-input states), and 131 random inputs beyond Table 5 (more than one block of inputs)
// on another car.
std::vector<State> propagate_all_states() {
  const State lo{0.0, 0.0, -kPi, -0.1, -0.1, -0.5}, hi{1.2, 5.0, kPi, 0.5, 0.5, 0.5};
  Rng rng(5);
  auto draw = [&](double widen) {
    State s{};
    for (int k = 0; k < 6; ++k) {
      const double mid = (lo[k] + hi[k]) / 2, half = (hi[k] - lo[k]) / 2 * widen;
      s[k] = rng.uniform(mid - half, mid + half);
    }
    return s;
  };
  std::vector<State> out;
  for (int k = 0; k < 2000; ++k) out.push_back(draw(1.0));
  for (int k = 0; k < 1000; ++k) out.push_back(draw(3.0));
  const double floor = 0.01;
  for (double vx : {0.0, -0.0, 1e-300, -1e-300, 1e-12, -1e-12, 0.004, -0.004, std::nextafter(floor, 0.0),
                    floor, std::nextafter(floor, 1.0), -std::nextafter(floor, 0.0), -floor,
                    -std::nextafter(floor, 1.0), 0.03, -0.03})
    for (int k = 0; k < 20; ++k) {
      State s = draw(1.0);
      s[3] = vx;
      out.push_back(s);
    }
  for (double r : {-50.0, -5.0, -1.5, 1.5, 5.0, 50.0})
    for (int k = 0; k < 20; ++k) {
      State s = draw(1.0);
      s[5] = r;
      if (k % 2) s[3] = 0.02 * rng.uniform(-1.0, 1.0);
      out.push_back(s);
    }
  for (double th : {kPi, -kPi, std::nextafter(kPi, 0.0), std::nextafter(-kPi, 0.0), std::nextafter(kPi, 4.0),
                    std::nextafter(-kPi, -4.0), kPi - 0.05, -kPi + 0.05, 0.0, -0.0, 2 * kPi, -7.0, 100.0})
    for (int k = 0; k < 20; ++k) {
      State s = draw(1.0);
      s[2] = th;
      out.push_back(s);
    }
  out.push_back(State{});
  out.push_back(State{-0.0, -0.0, -0.0, -0.0, -0.0, -0.0});
  out.push_back(State{0.0, 0.0, 0.0, 0.0, 0.0, 1.0});
  return out;
}

// 131 random inputs beyond Table 5 (three blocks of 64), and another car to drive them.
std::vector<Input> random_inputs() {
  Rng rng(9);
  std::vector<Input> inputs(131);
  for (Input& u : inputs)
    u = {rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02), rng.uniform(-1.3, 1.3), rng.uniform(1e-4, 1e-2)};
  return inputs;
}
constexpr DynamicBicycleParams kOtherCar{.mass_kg = 1.3, .inertia_kgm2 = 0.02, .cg_to_rear_m = 0.2,
                                         .cg_to_front_m = 0.17, .min_speed_mps = 0.05};

void expect_propagate_all_is_propagate(const DynamicBicycle& car, const std::vector<State>& states) {
  std::vector<State> all(static_cast<std::size_t>(car.input_count()));
  int mismatches = 0;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const State& x = states[k];
    car.propagate_all(x, all);
    for (int i = 0; i < car.input_count(); ++i) {
      const State one = car.propagate(x, i);
      if (std::memcmp(&all[i], &one, sizeof(State)) == 0) continue;
      if (++mismatches > 5) continue;
      int c = 0;
      while (std::memcmp(&all[i][c], &one[c], sizeof(double)) == 0) ++c;
      ADD_FAILURE() << std::setprecision(17) << "state " << k << " (" << x[0] << ", " << x[1] << ", " << x[2]
                    << ", " << x[3] << ", " << x[4] << ", " << x[5] << "), input " << i << ", coordinate " << c
                    << ": " << all[i][c] << " vs " << one[c];
    }
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(DynamicBicycle, PropagateAllIsPropagateBitForBit) {
  const std::vector<State> states = propagate_all_states();
  ASSERT_GT(states.size(), 3500u);
  expect_propagate_all_is_propagate(bicycle(task5_inputs()), states);
  expect_propagate_all_is_propagate(bicycle(task5_inputs(), {0.5, 3, Integrator::kRk4}), states);
  std::vector<Input> inputs = random_inputs();
  inputs[7] = {0.0, 0.0, 0.0, 0.001};
  inputs[64] = {0.005, 0.005, -0.0, 0.0};
  expect_propagate_all_is_propagate(DynamicBicycle(kOtherCar, inputs, {0.3, 1, Integrator::kRk4}), states);
  expect_propagate_all_is_propagate(DynamicBicycle(kOtherCar, inputs, {0.7, 2, Integrator::kRk4}), states);
}

// Beyond finite states the outputs must agree too, a NaN for a NaN.
TEST(DynamicBicycle, PropagateAllIsPropagateForNonFiniteStates) {
  const DynamicBicycle car = bicycle(task5_inputs());
  const double inf = INFINITY, nan = NAN;
  std::vector<State> all(58);
  for (const State& x : {State{0.6, 1.0, inf, 0.4, 0.0, 0.0}, State{0.6, 1.0, 1.0, inf, 0.0, 0.0},
                         State{0.6, 1.0, 1.0, -inf, 0.1, 0.0}, State{0.6, 1.0, 1.0, 0.3, nan, 0.0},
                         State{0.6, 1.0, 1.0, 0.3, 0.0, -inf}, State{nan, 1.0, 1.0, 0.3, 0.0, 0.2},
                         State{0.6, 1.0, 1e300, 1e300, -1e300, 1e300}}) {
    car.propagate_all(x, all);
    for (int i = 0; i < 58; ++i) {
      const State one = car.propagate(x, i);
      for (int c = 0; c < 6; ++c)
        ASSERT_TRUE(std::memcmp(&all[i][c], &one[c], sizeof(double)) == 0 ||
                    (std::isnan(all[i][c]) && std::isnan(one[c])))
            << "input " << i << " coordinate " << c << ": " << all[i][c] << " vs " << one[c];
    }
  }
}

// estimate_all: every coordinate but x and y is propagate()'s bit for bit, x and y are within
// the error bound it gives (which must be small, or the estimate saves nothing), and
// exact_position then gives propagate()'s x and y bit for bit. Same states and cars as above,
// with one substep (more have no estimate).
void expect_estimate_bounded_and_exact(const DynamicBicycle& car, const std::vector<State>& states) {
  const std::size_t n = static_cast<std::size_t>(car.input_count());
  std::vector<State> all(n);
  std::vector<double> error(n);
  std::vector<double> estimates(n * kPositionEstimateValues);
  int failures = 0;
  double worst_ratio = 0.0, largest_bound = 0.0;
  for (std::size_t k = 0; k < states.size() && failures < 5; ++k) {
    const State& x = states[k];
    ASSERT_TRUE(car.estimate_all(x, all, error, estimates));
    for (int i = 0; i < car.input_count() && failures < 5; ++i) {
      const State one = car.propagate(x, i);
      State end = all[i];
      for (int c = 2; c < 6; ++c)
        if (std::memcmp(&end[c], &one[c], sizeof(double)) != 0)
          ++failures, ADD_FAILURE() << "state " << k << ", input " << i << ", coordinate " << c;
      for (int c = 0; c < 2; ++c) {
        const double off = std::fabs(end[c] - one[c]);
        if (!(off <= error[i])) ++failures, ADD_FAILURE() << "state " << k << ", input " << i << ": " << off << " > " << error[i];
        if (off > 0.0) worst_ratio = std::fmax(worst_ratio, off / error[i]);
      }
      largest_bound = std::fmax(largest_bound, error[i]);
      car.exact_position(x, estimates, i, end);
      if (std::memcmp(&end, &one, sizeof(State)) != 0)
        ++failures, ADD_FAILURE() << std::setprecision(17) << "state " << k << ", input " << i << ": exact_position gives ("
                                  << end[0] << ", " << end[1] << ") for (" << one[0] << ", " << one[1] << ")";
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_LT(largest_bound, 1e-9);  // metres, on states up to three times task 5's bounds
  // Nor loose by orders of magnitude (measured: the largest error is 0.0135 of its bound). The
  // bound's terms are each larger than the errors seen, so the argument in propagate_block,
  // not this test, shows each is needed.
  EXPECT_GT(worst_ratio, 1e-3);
  std::ostringstream text;
  text << worst_ratio;
  ::testing::Test::RecordProperty("worst_error_over_bound", text.str());
}

TEST(DynamicBicycle, EstimateAllIsBoundedAndExactPositionIsPropagate) {
  const std::vector<State> states = propagate_all_states();
  expect_estimate_bounded_and_exact(bicycle(task5_inputs()), states);
  const std::vector<Input> inputs = random_inputs();
  expect_estimate_bounded_and_exact(DynamicBicycle(kOtherCar, inputs, {0.3, 1, Integrator::kRk4}), states);
}

TEST(DynamicBicycle, NoEstimateWithSubsteps) {
  const DynamicBicycle car = bicycle(task5_inputs(), {0.5, 3, Integrator::kRk4});
  std::vector<State> all(58);
  std::vector<double> error(58, -1.0);
  std::vector<double> estimates(58 * kPositionEstimateValues);
  EXPECT_FALSE(car.estimate_all(State{0.6, 1.0, 1.5, 0.4, 0.0, 0.0}, all, error, estimates));
  EXPECT_EQ(error[0], -1.0);
}

// Non-finite states: the exact positions are still propagate()'s (NaN for NaN), and a bound
// that is finite still holds.
TEST(DynamicBicycle, EstimateOfNonFiniteStates) {
  const DynamicBicycle car = bicycle(task5_inputs());
  const double inf = INFINITY, nan = NAN;
  std::vector<State> all(58);
  std::vector<double> error(58);
  std::vector<double> estimates(58 * kPositionEstimateValues);
  for (const State& x : {State{0.6, 1.0, inf, 0.4, 0.0, 0.0}, State{0.6, 1.0, 1.0, inf, 0.0, 0.0},
                         State{0.6, 1.0, 1.0, 0.3, nan, 0.0}, State{0.6, 1.0, 1.0, 0.3, 0.0, -inf},
                         State{nan, 1.0, 1.0, 0.3, 0.0, 0.2}, State{0.6, 1.0, 1e300, 1e300, -1e300, 1e300},
                         State{0.6, 1.0, 3e5, 0.3, 0.0, 0.2}}) {
    ASSERT_TRUE(car.estimate_all(x, all, error, estimates));
    for (int i = 0; i < 58; ++i) {
      const State one = car.propagate(x, i);
      for (int c = 0; c < 2; ++c)
        if (std::isfinite(error[i]) && std::isfinite(one[c])) {
          EXPECT_LE(std::fabs(all[i][c] - one[c]), error[i]);
        }
      State end = all[i];
      car.exact_position(x, estimates, i, end);
      for (int c = 0; c < 6; ++c)
        ASSERT_TRUE(std::memcmp(&end[c], &one[c], sizeof(double)) == 0 || (std::isnan(end[c]) && std::isnan(one[c])))
            << "input " << i << " coordinate " << c << ": " << end[c] << " vs " << one[c];
    }
  }
}

TEST(DynamicBicycle, EstimateAllAllocatesNothing) {
  const DynamicBicycle car = bicycle(task5_inputs());
  std::vector<State> all(58);
  std::vector<double> error(58);
  std::vector<double> estimates(58 * kPositionEstimateValues);
  const long before = testing::allocation_count();
  for (int k = 0; k < 100; ++k) {
    car.estimate_all(State{0.6, 1.0, 1.5, 0.4, 0.01 * k, 0.0}, all, error, estimates);
    car.exact_position(State{0.6, 1.0, 1.5, 0.4, 0.01 * k, 0.0}, estimates, k % 58, all[k % 58]);
  }
  EXPECT_EQ(testing::allocation_count() - before, 0);
}

// The bicycle without its estimate: select_input then makes every candidate exact at once.
class WithoutEstimate final : public Model {
 public:
  explicit WithoutEstimate(const Model& m) : m_(m) {}
  int state_dim() const override { return m_.state_dim(); }
  int input_count() const override { return m_.input_count(); }
  State derivative(const State& x, int input) const override { return m_.derivative(x, input); }
  State propagate(const State& x, int input) const override { return m_.propagate(x, input); }
  void propagate_all(const State& x, std::span<State> out) const override { m_.propagate_all(x, out); }

 private:
  const Model& m_;
};

// x_rand's Vx moved so that candidate i's exact distance to it equals x_near's to within a few
// units in the last place (bisection on the sign of the difference), and the values either side:
// the ties and near-ties an estimate must not decide. None when the difference keeps its sign.
std::vector<State> near_ties(const Metric& metric, const State& x_near, const State& end_i, State x_rand) {
  auto gap = [&](double vx) {
    x_rand[3] = vx;
    return metric(x_near, x_rand) - metric(end_i, x_rand);
  };
  double lo = -50.0, hi = 50.0;
  const bool lo_sign = std::signbit(gap(lo));
  if (lo_sign == std::signbit(gap(hi))) return {};
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (std::signbit(gap(mid)) == lo_sign ? lo : hi) = mid;
  }
  std::vector<State> out;
  for (const double vx : {lo, hi, std::nextafter(lo, -100.0), std::nextafter(hi, 100.0)}) {
    x_rand[3] = vx;
    out.push_back(x_rand);
  }
  return out;
}

// select_input with estimated positions makes the same choice, the same end state and the same
// validity checks as with every candidate exact: task 5's car and a car of 131 inputs (three
// blocks of candidates), x_near over the states above, and x_rand uniform in the state bounds,
// at one candidate's exact end (a distance of 0 to beat), at x_near (nothing beats d_min = 0),
// and at near-ties of one candidate with x_near (where an estimate without its error bound
// decides wrongly: with position_error_lower_bounds returning d itself, this test fails).
void expect_estimate_changes_no_choice(const Scenario& s, const ScenarioSetup& setup, const Model& car) {
  const WithoutEstimate plain(car);
  Problem estimated = setup.problem(s);
  estimated.model = &car;
  Problem exact = estimated;
  exact.model = &plain;
  const int n = car.input_count();
  Candidates a(n), b(n);
  ASSERT_TRUE(car.estimate_all(s.start, a.states, a.position_error, a.estimates));
  std::vector<State> ends(static_cast<std::size_t>(n));
  Rng rng(21);
  std::int64_t checks = 0;
  int chosen = 0, calls = 0, ties = 0;
  const std::vector<State> states = propagate_all_states();
  for (std::size_t k = 0; k < states.size(); k += 2) {
    const State& x_near = states[k];
    State uniform{};
    for (int i = 0; i < 6; ++i) uniform[i] = rng.uniform(s.space.lower[i], s.space.upper[i]);
    car.propagate_all(x_near, ends);
    const State& end_i = ends[k % static_cast<std::size_t>(n)];
    std::vector<State> queries = near_ties(*estimated.metric, x_near, end_i, uniform);
    ties += static_cast<int>(queries.size());
    for (const State& q : {uniform, end_i, x_near}) queries.push_back(q);
    for (const State& x_rand : queries) {
      State new_a{}, new_b{};
      std::int64_t checks_a = 0, checks_b = 0;
      const int ia = select_input(estimated, x_near, x_rand, a, &new_a, &checks_a);
      const int ib = select_input(exact, x_near, x_rand, b, &new_b, &checks_b);
      ++calls;
      ASSERT_EQ(ia, ib) << "state " << k;
      ASSERT_EQ(checks_a, checks_b) << "state " << k;
      ASSERT_EQ(std::memcmp(&new_a, &new_b, sizeof(State)), 0) << "state " << k;
      chosen += ia >= 0;
      checks += checks_a;
    }
  }
  EXPECT_GT(chosen, calls / 8);  // the cases compared include many choices and checks
  EXPECT_GT(checks, 4 * calls);
  EXPECT_GT(ties, calls / 8);
}

TEST(SelectInput, EstimatedPositionsChangeNoChoiceAndNoCheck) {
  const Scenario s = testing::load_or_die("scenarios/task5.json");
  const ScenarioSetup setup = build_setup(s);
  expect_estimate_changes_no_choice(s, setup, *setup.model);
  const std::vector<Input> inputs = random_inputs();
  expect_estimate_changes_no_choice(s, setup, bicycle(inputs));
}

TEST(DynamicMetric, ByHand) {
  const Metric m = testing::dynamic_metric(1.0, 0.2, 0.5, 2.0, 0.25);
  const State a{0.1, 0.5, 0.3, 0.4, 0.0, 0.1};
  const State b{0.4, 1.5, -0.2, 0.3, 0.05, -0.3};
  // 1 * 0.3 + 0.2 * 1.0 + 0.5 * 0.5 + 2 * (0.1 + 0.05) + 0.25 * 0.4
  EXPECT_NEAR(m(a, b), 0.3 + 0.2 + 0.25 + 0.3 + 0.1, 1e-15);
  EXPECT_DOUBLE_EQ(m(a, b), m(b, a));
  EXPECT_EQ(m(a, a), 0.0);
  EXPECT_EQ(m.position_count, 0);
}

TEST(DynamicMetric, HeadingWrapsAndIsNotDividedByPi) {
  const Metric m = testing::dynamic_metric(0.0, 0.0, 0.5, 0.0, 0.0);
  EXPECT_NEAR(m(State{0, 0, 3.0, 0, 0, 0}, State{0, 0, -3.0, 0, 0, 0}), 0.5 * (2 * kPi - 6.0), 1e-15);
  EXPECT_NEAR(m(State{0, 0, 0.0, 0, 0, 0}, State{0, 0, -kPi, 0, 0, 0}), 0.5 * kPi, 1e-15);
}

TEST(DynamicMetric, ZeroYWeightIsThePapersXOnlyForm) {
  const Metric m = testing::dynamic_metric(1.0, 0.0, 0.5, 1.0, 1.0);
  const State a{0.6, 0.3, 1.5, 0.4, 0.0, 0.0};
  State b = a;
  b[1] = 4.7;
  EXPECT_EQ(m(a, b), 0.0);
  b[0] = 0.7;
  EXPECT_NEAR(m(a, b), 0.1, 1e-15);
}

TEST(DynamicMetric, RejectsOtherStateSpaces) {
  StateSpace kin;
  kin.dim = 3;
  kin.names = {"x_m", "y_m", "theta_rad"};
  kin.is_angle = {false, false, true};
  EXPECT_THROW(testing::dynamic_metric(1, 1, 1, 1, 1, kin), std::invalid_argument);
  StateSpace no_angle = testing::task5_space();
  no_angle.is_angle[2] = false;
  EXPECT_THROW(testing::dynamic_metric(1, 1, 1, 1, 1, no_angle), std::invalid_argument);
  StateSpace renamed = testing::task5_space();
  renamed.names[5] = "omega_radps";
  EXPECT_THROW(testing::dynamic_metric(1, 1, 1, 1, 1, renamed), std::invalid_argument);
  // And the kinematic scenario refuses it at load time.
  const ScenarioLoad load = load_scenario_text(
      [] {
        std::ifstream in(testing::source_path("scenarios/task1.json"));
        std::string t((std::istreambuf_iterator<char>(in)), {});
        const std::string from = R"("metric": {"type": "kinematic", "position_weight": 0.8, "heading_weight": 0.2})";
        const std::string to = R"("metric": {"type": "dynamic", "x_weight": 1, "y_weight": 1, "heading_weight": 1, "velocity_weight": 1, "yaw_rate_weight": 1})";
        t.replace(t.find(from), from.size(), to);
        return t;
      }(),
      "task1-dynamic.json");
  ASSERT_FALSE(load.scenario);
  ASSERT_EQ(load.diagnostics.size(), 1u);
  EXPECT_EQ(load.diagnostics[0].pointer, "/metric/type");
}

TEST(DynamicMetric, KdTreeMatchesLinearScan) {
  const Metric m = testing::dynamic_metric(1.0, 0.2, 0.5, 1.0, 0.5);
  const StateSpace space = testing::task5_space();
  NearestKdTree tree(m, 3000);
  LinearNearest scan(m, 3000);
  Rng rng(11);
  auto draw = [&] {
    State s{};
    for (int i = 0; i < 6; ++i) s[i] = rng.uniform(space.lower[i], space.upper[i]);
    return s;
  };
  for (int k = 0; k < 3000; ++k) {
    const State s = draw();
    tree.insert(s);
    scan.insert(s);
    if (k % 10 == 0) {
      const State q = draw();
      ASSERT_EQ(tree.nearest(q), scan.nearest(q)) << k;
    }
  }
}

std::string task5_text() {
  std::ifstream in(testing::source_path("scenarios/task5.json"));
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

TEST(Task5, ValidatesWithTable5InputsAndValidQueries) {
  const Scenario s = testing::load_or_die("scenarios/task5.json");
  ASSERT_EQ(s.space.dim, 6);
  ASSERT_EQ(s.model.inputs.size(), 58u);
  EXPECT_EQ(s.model.inputs[0], (Input{0.0, 0.0, 0.0, 0.001}));  // u1: stop
  auto expect_input = [&](int u, double force, double steer_deg) {
    const Input& in = s.model.inputs[u - 1];
    EXPECT_DOUBLE_EQ(in[0], force) << "u" << u;
    EXPECT_DOUBLE_EQ(in[1], force) << "u" << u;
    EXPECT_NEAR(in[2], steer_deg * kDeg, 1e-15) << "u" << u;
    EXPECT_EQ(in[3], 0.001) << "u" << u;
  };
  expect_input(2, 0.005, -45);
  expect_input(20, 0.005, 45);
  expect_input(25, 0.001, -25);
  expect_input(39, 0.001, 45);
  expect_input(40, -0.001, -45);
  expect_input(58, -0.001, 45);
  const ScenarioSetup setup = build_setup(s);
  const Problem p = setup.problem(s);
  EXPECT_TRUE(state_valid(p, s.start));
  EXPECT_TRUE(state_valid(p, s.goal));
  EXPECT_EQ(s.start[2], kPi / 2);
  // The paper's bounds.
  EXPECT_EQ(s.space.lower, (State{0.0, 0.0, -kPi, -0.1, -0.1, -0.5}));
  EXPECT_EQ(s.space.upper, (State{1.2, 5.0, kPi, 0.5, 0.5, 0.5}));
  EXPECT_GT(s.metric_params.at("y_weight"), 0.0);
  // Five Gaussian random starts, all valid.
  EXPECT_EQ(s.random_queries.distribution, StartDistribution::kGaussian);
  const std::vector<State> starts = random_query_starts(s, setup);
  ASSERT_EQ(starts.size(), 5u);
  for (const State& x : starts) EXPECT_TRUE(state_valid(p, x));
}

TEST(Task5, ExactIntegratorIsRejected) {
  std::string t = task5_text();
  const std::string from = R"("integrator": "rk4")";
  t.replace(t.find(from), from.size(), R"("integrator": "exact")");
  const ScenarioLoad load = load_scenario_text(t, "task5-exact.json");
  ASSERT_FALSE(load.scenario);
  ASSERT_EQ(load.diagnostics.size(), 1u);
  EXPECT_EQ(load.diagnostics[0].pointer, "/planner/integrator");
}

// Measured with this code: U-PDF solved the task-5 construction query in 89 of seeds 1..200
// (0.445) and in 12 of seeds 1..30 (0.40). The bounds are 3.5 standard deviations of a
// 30-seed rate around 0.445 (sd 2.7 runs).
TEST(Task5Statistics, UniformSolvesTheConstructionQueryAtTheMeasuredRate) {
  const Scenario s = testing::load_or_die("scenarios/task5.json");
  const ScenarioSetup setup = build_setup(s);
  auto sampler = sampler_spec("uniform").make({&s.space, s.goal, s.planner.goal_bias, nullptr, Json::object()});
  Rrt rrt(setup.problem(s));
  constexpr int kSeeds = 30;
  int solved = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Rng rng(seed);
    const PlanOutcome r = rrt.plan(s.start, *sampler, rng);
    solved += r.success;
    if (r.success) {
      EXPECT_TRUE(within_tolerance(s.space, rrt.tree().state[r.goal_vertex], s.goal, s.planner.goal_tolerance));
    }
  }
  EXPECT_GE(solved, 4);
  EXPECT_LE(solved, 23);
}

}  // namespace
}  // namespace rrtbench
