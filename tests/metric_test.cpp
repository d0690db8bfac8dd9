#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/metric.h"
#include "test_support.h"

namespace rrtbench {
namespace {

StateSpace task_space() { return testing::task1_space(); }

Metric kinematic(double w1, double w2) {
  return builtin_metrics().at("kinematic").build({{"position_weight", w1}, {"heading_weight", w2}},
                                                 task_space());
}

TEST(Metric, KinematicByHand) {
  const Metric m = kinematic(0.8, 0.2);
  // A 3-4-5 step, a quarter turn: 0.8 * 0.5 / sqrt(1.8^2 + 1.125^2) + 0.2 * (pi/2) / pi.
  const double expected = 0.8 * 0.5 / std::sqrt(1.8 * 1.8 + 1.125 * 1.125) + 0.2 * 0.5;
  EXPECT_NEAR(m(State{0.1, 0.2, 0.0}, State{0.4, 0.6, std::numbers::pi / 2}), expected, 1e-15);
}

TEST(Metric, HeadingDifferenceWrapsAroundPi) {
  const Metric m = kinematic(0.9, 0.1);
  // 3.0 and -3.0 rad are 2*pi - 6 apart on the circle, not 6.
  EXPECT_NEAR(m(State{1, 1, 3.0}, State{1, 1, -3.0}), 0.1 * (2 * std::numbers::pi - 6.0) / std::numbers::pi, 1e-15);
  // Opposite headings are the farthest apart: the heading term is then exactly w2.
  EXPECT_NEAR(m(State{1, 1, 0.0}, State{1, 1, -std::numbers::pi}), 0.1, 1e-15);
}

TEST(Metric, IsSymmetricZeroOnEqualStatesAndAtMostOneAcrossTheBounds) {
  const Metric m = kinematic(0.8, 0.2);
  Rng rng(3);
  for (int k = 0; k < 1000; ++k) {
    const State a{rng.uniform(0, 1.8), rng.uniform(0, 1.125), rng.uniform(-3.14, 3.14)};
    const State b{rng.uniform(0, 1.8), rng.uniform(0, 1.125), rng.uniform(-3.14, 3.14)};
    EXPECT_DOUBLE_EQ(m(a, b), m(b, a));
    EXPECT_EQ(m(a, a), 0.0);
    EXPECT_LE(m(a, b), 1.0 + 1e-12);  // w1 + w2 = 1 and both terms are normalised to [0, 1]
  }
}

TEST(Metric, RejectsAStateWithoutHeading) {
  StateSpace s = task_space();
  s.is_angle = {false, false, false};
  EXPECT_THROW(builtin_metrics().at("kinematic").build({{"position_weight", 1}, {"heading_weight", 0}}, s),
               std::invalid_argument);
}

TEST(Metric, Task1UsesThePapersWeights) {
  const Scenario s = testing::load_or_die("scenarios/task1.json");
  EXPECT_EQ(s.metric_type, "kinematic");
  EXPECT_EQ(s.metric_params.at("position_weight"), 0.8);
  EXPECT_EQ(s.metric_params.at("heading_weight"), 0.2);
}

// to_each is between() for many states at once, bit for bit: on the kinematic layout and the
// dynamic one with six weighted terms (their own passes), with a zero heading weight and under
// the dynamic metric with a zero y weight, the paper's literal form (the general passes), and
// with headings more than 2 pi apart (between's fmod).
TEST(Metric, ToEachIsBetweenBitForBit) {
  const Metric dynamic = testing::dynamic_metric(0.4, 0.3, 0.2, 0.05, 0.05);
  const Metric x_only = testing::dynamic_metric(1.0, 0.0, 0.5, 1.0, 0.5);
  Rng rng(11);
  for (const Metric& m : {kinematic(0.8, 0.2), kinematic(1.0, 0.0), dynamic, x_only}) {
    for (const double spread : {3.14, 20.0}) {
      std::vector<State> a(77);
      for (State& s : a)
        for (int i = 0; i < m.dim; ++i) s[i] = rng.uniform(-spread, spread);
      State b{};
      for (int i = 0; i < m.dim; ++i) b[i] = rng.uniform(-spread, spread);
      std::vector<double> out(a.size());
      m.to_each(a.data(), static_cast<int>(a.size()), b, out.data());
      for (std::size_t j = 0; j < a.size(); ++j)
        ASSERT_EQ(std::bit_cast<std::uint64_t>(out[j]), std::bit_cast<std::uint64_t>(m(a[j], b)))
            << "dim " << m.dim << ", spread " << spread << ", state " << j;
    }
  }
}

// position_error_lower_bounds bounds how far to_each falls when x and y move by up to e each,
// from either end (the bound is given the moved state's distance): every metric layout, e from
// 1e-15 to 1e-2, moves of exactly e (the corners) and within, states spread wide and close to
// b (where rounding is largest relative to the move).
TEST(Metric, PositionErrorSlackBoundsTheMove) {
  const Metric dynamic = testing::dynamic_metric(0.4, 0.3, 0.2, 0.05, 0.05);
  const Metric x_only = testing::dynamic_metric(1.0, 0.0, 0.5, 1.0, 0.5);
  Rng rng(12);
  int tight = 0, compared = 0;
  for (const Metric& m : {kinematic(0.8, 0.2), kinematic(1.0, 0.0), dynamic, x_only})
    for (const double e : {1e-15, 1e-12, 1e-9, 1e-6, 1e-2})
      for (const double spread : {1e-6, 1.0, 20.0})
        for (int k = 0; k < 2000; ++k) {
          State a{}, b{};
          for (int i = 0; i < m.dim; ++i) b[i] = rng.uniform(-3.0, 3.0), a[i] = b[i] + rng.uniform(-spread, spread);
          State moved = a;
          for (int i = 0; i < 2; ++i) moved[i] += k % 4 == 0 ? (rng.uniform01() < 0.5 ? -e : e) : rng.uniform(-e, e);
          const double e_actual = std::fmax(std::fabs(moved[0] - a[0]), std::fabs(moved[1] - a[1]));
          double d = 0.0, d_moved = 0.0;
          m.to_each(&a, 1, b, &d);
          m.to_each(&moved, 1, b, &d_moved);
          double from_moved = 0.0, from_a = 0.0;
          m.position_error_lower_bounds(&d_moved, &e_actual, 1, &from_moved);
          m.position_error_lower_bounds(&d, &e_actual, 1, &from_a);
          ASSERT_LE(from_moved, d) << "dim " << m.dim << ", e " << e << ", spread " << spread;
          ASSERT_LE(from_a, d_moved) << "dim " << m.dim << ", e " << e << ", spread " << spread;
          tight += d - from_moved < 2.0 * std::fabs(d - d_moved);
          ++compared;
        }
  EXPECT_GT(tight, compared / 100);  // the bound is not loose by orders of magnitude
}

}  // namespace
}  // namespace rrtbench
