// The motion inside a tree edge (core/models/edge_path.h), which the tree figures draw: against
// the kinematic car's closed-form arc, and against a much finer integration of the dynamic
// bicycle on the edges of a tree the planner grew.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/models/dynamic_bicycle.h"
#include "core/models/edge_path.h"
#include "core/models/kinematic_car.h"
#include "core/planning/planner_registry.h"
#include "core/samplers/uniform_sampler.h"
#include "test_support.h"

namespace rrtbench {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double angle_gap(double a, double b) { return std::fabs(wrap_angle(a - b)); }

TEST(EdgeInterior, FollowsTheKinematicCarsArcAndWrapsTheHeading) {
  const StepParams step{.step_s = 0.4, .substeps = 1, .integrator = Integrator::kRk4};
  const KinematicCar car(KinematicCarParams{0.255}, {{0.05, 30 * kDeg, 0, 0}, {-0.05, -45 * kDeg, 0, 0}, {0.05, 0, 0, 0}},
                         step);
  const State x{0.3, 0.4, std::numbers::pi - 0.01};  // a left turn crosses +pi
  for (int input = 0; input < 3; ++input) {
    SCOPED_TRACE(input);
    const std::vector<State> inside = edge_interior(car, step, x, input, 8);
    ASSERT_EQ(inside.size(), 7u);
    for (int k = 1; k < 8; ++k) {
      const State exact = car.exact_arc(x, input, 0.4 * k / 8);
      const State& s = inside[static_cast<std::size_t>(k - 1)];
      EXPECT_NEAR(s[0], exact[0], 1e-12) << k;
      EXPECT_NEAR(s[1], exact[1], 1e-12) << k;
      EXPECT_LT(angle_gap(s[2], exact[2]), 1e-12) << k;
      EXPECT_GE(s[2], -std::numbers::pi);
      EXPECT_LT(s[2], std::numbers::pi);
    }
  }
  EXPECT_TRUE(edge_interior(car, step, x, 0, 1).empty());  // one segment: nothing inside
  EXPECT_THROW((void)edge_interior(car, step, x, 0, 0), std::invalid_argument);
}

// Task 5's dynamic bicycle on the edges of a grown tree: every state inside an edge is where a
// 64-times finer RK4 puts it, and the edge ends at its vertex (the model's own step) as closely.
TEST(EdgeInterior, FollowsTheDynamicBicycleOnAGrownTreeAndEndsAtEachVertex) {
  const Scenario s = testing::load_or_die("scenarios/task5.json");
  const ScenarioSetup setup = build_setup(s);
  const Problem p = setup.problem(s);
  auto planner = planner_spec("rrt").build(p, nullptr);
  UniformSampler sampler(s.space);
  Rng rng(3);
  (void)planner->plan(s.start, sampler, rng);
  const Tree& tree = planner->tree();
  ASSERT_GT(tree.size(), 100);
  const StepParams& step = s.model.step;
  const auto* bicycle = dynamic_cast<const DynamicBicycle*>(p.model);
  ASSERT_NE(bicycle, nullptr);
  constexpr int kSegments = 8;
  double worst_position = 0.0, worst_other = 0.0, worst_end = 0.0;
  for (int v = 1; v < tree.size(); v += 7) {
    const State& from = tree.state[tree.parent[v]];
    const int input = tree.input[v];
    const std::vector<State> inside = edge_interior(*p.model, step, from, input, kSegments);
    ASSERT_EQ(inside.size(), static_cast<std::size_t>(kSegments - 1));
    for (int k = 1; k < kSegments; ++k) {
      const State fine = bicycle->integrate(from, input, step.step_s * k / kSegments, 64 * k * step.substeps);
      for (int i = 0; i < s.space.dim; ++i) {
        const double gap = i == 2 ? angle_gap(inside[k - 1][i], fine[i]) : std::fabs(inside[k - 1][i] - fine[i]);
        (i < 2 ? worst_position : worst_other) = std::max(i < 2 ? worst_position : worst_other, gap);
      }
    }
    // The edge's last piece, one more segment on from the last state inside, lands on the vertex.
    const State last = bicycle->integrate(inside.back(), input, step.step_s / kSegments, step.substeps);
    for (int i = 0; i < 2; ++i) worst_end = std::max(worst_end, std::fabs(last[i] - tree.state[v][i]));
  }
  EXPECT_LT(worst_position, 1e-7);  // metres: invisible in a figure
  EXPECT_LT(worst_other, 1e-5);     // heading, velocities and yaw rate, in their SI units
  EXPECT_LT(worst_end, 1e-4);  // metres: the single RK4 step the planner takes against the refined one
  EXPECT_GT(worst_end, 0.0);   // (they are different integrations, not one copied)
}

}  // namespace
}  // namespace rrtbench
