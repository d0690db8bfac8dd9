#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>

#include "core/models/kinematic_car.h"
#include "core/planning/rrt.h"
#include "core/run_metrics/run_metric.h"
#include "core/samplers/goal_bias_sampler.h"
#include "core/samplers/sampler_registry.h"
#include "test_support.h"

#include "allocation_counter.h"

namespace rrtbench {
namespace {

using testing::load_or_die;
using testing::tree_hash;

constexpr double kDeg = std::numbers::pi / 180.0;

// A small hand-checkable setting: an open 3 x 2 m world, the paper's metric weights.
struct Fixture {
  StateSpace space;
  World world;
  KinematicCar car;
  Metric metric;
  Problem problem;

  Fixture(std::vector<Input> inputs, std::vector<Obstacle> obstacles = {})
      : space(make_space()),
        world(Rect{0, 0, 3, 2}, std::move(obstacles), FootprintDef{}),
        car(KinematicCarParams{0.255}, std::move(inputs), StepParams{1.0, 1, Integrator::kRk4}),
        metric(builtin_metrics().at("kinematic").build({{"position_weight", 0.8}, {"heading_weight", 0.2}}, space)) {
    problem.model = &car;
    problem.world = &world;
    problem.space = &space;
    problem.metric = &metric;
    problem.start = {1.0, 1.0, 0.0};
    problem.goal = {2.5, 1.0, 0.0};
    problem.goal_tolerance = {0.05, 0.05, 0.2};
    problem.max_iterations = 100;
  }
  static StateSpace make_space() {
    StateSpace s;
    s.dim = 3;
    s.names = {"x_m", "y_m", "theta_rad"};
    s.is_angle = {false, false, true};
    s.lower = {0, 0, -std::numbers::pi};
    s.upper = {3, 2, std::numbers::pi};
    return s;
  }
};

TEST(SelectInput, PicksTheClosestAndKeepsTheEarlierOfEqualInputs) {
  // Inputs 1 and 2 are the same move; the sample straight ahead is reached best by them.
  Fixture f({{0.0, 0.0, 0, 0}, {0.05, 0.0, 0, 0}, {0.05, 0.0, 0, 0}, {0.01, 0.0, 0, 0}, {0.05, 30 * kDeg, 0, 0}});
  Rrt rrt(f.problem);
  State x_new;
  std::int64_t checks = 0;
  EXPECT_EQ(rrt.select_input({1.0, 1.0, 0.0}, {1.5, 1.0, 0.0}, &x_new, &checks), 1);
  EXPECT_NEAR(x_new[0], 1.05, 1e-12);
  // Input 1 improves on d(x_near) and is checked; input 2 only ties and input 3 and 4 are
  // farther, so they are never collision-checked.
  EXPECT_EQ(checks, 1);
}

TEST(SelectInput, NothingImprovesMeansNoVertex) {
  Fixture f({{0.0, 0.0, 0, 0}, {0.05, 0.0, 0, 0}, {0.05, 20 * kDeg, 0, 0}});
  Rrt rrt(f.problem);
  State x_new{9, 9, 9};
  std::int64_t checks = 0;
  // The sample is straight behind: every forward move gets farther; stop only ties.
  EXPECT_EQ(rrt.select_input({1.0, 1.0, 0.0}, {0.5, 1.0, 0.0}, &x_new, &checks), -1);
  EXPECT_EQ(checks, 0);
  EXPECT_EQ(x_new, (State{9, 9, 9}));  // untouched
}

TEST(SelectInput, OnlyStopTiesAndIsNeverChosen) {
  Fixture f({{0.0, 0.0, 0, 0}});
  Rrt rrt(f.problem);
  State x_new;
  std::int64_t checks = 0;
  EXPECT_EQ(rrt.select_input({1.0, 1.0, 0.0}, {1.0, 1.0, 0.0}, &x_new, &checks), -1);
  EXPECT_EQ(checks, 0);
}

TEST(SelectInput, ACollidingBestFallsBackToTheBestValidImprovement) {
  // A wall 1 mm in front of where the fast straight move would end.
  const double front = 0.39 - 0.0675;
  std::vector<Obstacle> wall = {{{{1.0 + front + 0.04, 0.5}, {1.3 + front, 0.5}, {1.3 + front, 1.5}, {1.0 + front + 0.04, 1.5}}}};
  Fixture f({{0.05, 0.0, 0, 0}, {0.01, 0.0, 0, 0}}, std::move(wall));
  Rrt rrt(f.problem);
  State x_new;
  std::int64_t checks = 0;
  EXPECT_EQ(rrt.select_input({1.0, 1.0, 0.0}, {2.0, 1.0, 0.0}, &x_new, &checks), 1);
  EXPECT_NEAR(x_new[0], 1.01, 1e-12);
  EXPECT_EQ(checks, 2);  // the fast move improved and was checked (in collision), then the slow one
}

TEST(SelectInput, StateOutsideTheBoundsIsInvalid) {
  Fixture f({{0.05, 0.0, 0, 0}});
  f.space.upper[0] = 1.02;  // the move ends at x = 1.05
  Rrt rrt(f.problem);
  State x_new;
  std::int64_t checks = 0;
  EXPECT_EQ(rrt.select_input({1.0, 1.0, 0.0}, {2.0, 1.0, 0.0}, &x_new, &checks), -1);
  EXPECT_EQ(checks, 1);
}

Scenario unreachable(Scenario s) {
  for (int i = 0; i < s.space.dim; ++i) s.planner.goal_tolerance[i] = 1e-12;
  return s;
}

TEST(Rrt, TreeInvariantsHoldOnTask1) {
  const Scenario s = load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  const Problem p = setup.problem(s);
  auto sampler = sampler_spec("uniform").make({&s.space, s.goal, s.planner.goal_bias, nullptr, Json::object()});
  Rrt rrt(p);
  Rng rng(5);
  const PlanOutcome r = rrt.plan(p.start, *sampler, rng);
  const Tree& t = rrt.tree();
  const MetricValues m = compute_run_metrics(p, t, r);
  ASSERT_EQ(t.size(), metric_value(m, "tree_vertices"));
  EXPECT_EQ(metric_value(m, "added_vertices"), t.size() - 1);
  EXPECT_DOUBLE_EQ(metric_value(m, "connectivity"), (t.size() - 1.0) / r.iterations);
  EXPECT_EQ(t.state[0], p.start);
  for (int v = 1; v < t.size(); ++v) {
    const int parent = t.parent[v];
    ASSERT_GE(parent, 0);
    ASSERT_LT(parent, v);
    // Each vertex is one planner step from its parent, valid, and strictly closer to the sample
    // that made it than its parent was.
    EXPECT_EQ(t.state[v], setup.model->propagate(t.state[parent], t.input[v]));
    EXPECT_TRUE(state_valid(p, t.state[v]));
    EXPECT_LT(setup.metric(t.state[v], t.sample[v]), setup.metric(t.state[parent], t.sample[v]));
  }
  if (r.success) {
    EXPECT_LT(r.iterations, p.max_iterations + 1);
    EXPECT_TRUE(within_tolerance(s.space, t.state[r.goal_vertex], p.goal, p.goal_tolerance));
    ASSERT_EQ(r.path.front(), 0);
    ASSERT_EQ(r.path.back(), r.goal_vertex);
    EXPECT_EQ(metric_value(m, "path_vertices"), static_cast<double>(r.path.size()));
    EXPECT_EQ(r.first_path, r.path);
    EXPECT_EQ(r.first_solution_iteration, r.iterations);
    double length = 0;
    for (std::size_t i = 1; i < r.path.size(); ++i) {
      EXPECT_EQ(t.parent[r.path[i]], r.path[i - 1]);
      length += std::hypot(t.state[r.path[i]][0] - t.state[r.path[i - 1]][0],
                           t.state[r.path[i]][1] - t.state[r.path[i - 1]][1]);
    }
    EXPECT_NEAR(metric_value(m, "path_length_m"), length, 1e-12);
    double cost = 0;
    for (std::size_t i = 1; i < r.path.size(); ++i) cost += setup.metric(t.state[r.path[i - 1]], t.state[r.path[i]]);
    EXPECT_NEAR(metric_value(m, "best_cost"), cost, 1e-12);
  }
  // Each parent is what a linear scan (MSL's SelectNode) picks among the vertices before it.
  for (int v = 1; v < t.size(); ++v) {
    int scan = 0;
    for (int u = 1; u < v; ++u)
      if (setup.metric(t.state[u], t.sample[v]) < setup.metric(t.state[scan], t.sample[v])) scan = u;
    ASSERT_EQ(t.parent[v], scan) << "vertex " << v;
  }
  // The goal vertex is the one nearest the goal (earliest of equals), as MSL tracks it.
  int nearest = 0;
  for (int v = 1; v < t.size(); ++v)
    if (setup.metric(t.state[v], p.goal) < setup.metric(t.state[nearest], p.goal)) nearest = v;
  EXPECT_EQ(r.goal_vertex, nearest);
}

TEST(Rrt, SameSeedSameTreeOtherSeedOtherTree) {
  const Scenario s = load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  auto run = [&](std::uint64_t seed) {
    auto sampler = sampler_spec("goal-bias").make({&s.space, s.goal, s.planner.goal_bias, nullptr, Json::object()});
    Rrt rrt(setup.problem(s));
    Rng rng(seed);
    const PlanOutcome r = rrt.plan(s.start, *sampler, rng);
    return std::pair{tree_hash(rrt.tree()), r.iterations};
  };
  const auto a = run(42);
  EXPECT_EQ(a, run(42));
  EXPECT_NE(a.first, run(43).first);
}

TEST(Rrt, StopsAtTheIterationBudget) {
  const Scenario s = unreachable(load_or_die("scenarios/task1.json"));
  const ScenarioSetup setup = build_setup(s);
  Problem p = setup.problem(s);
  p.max_iterations = 1500;
  auto sampler = sampler_spec("uniform").make({&s.space, s.goal, s.planner.goal_bias, nullptr, Json::object()});
  Rrt rrt(p);
  Rng rng(1);
  const PlanOutcome r = rrt.plan(p.start, *sampler, rng);
  const MetricValues m = compute_run_metrics(p, rrt.tree(), r);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.iterations, 1500);
  EXPECT_TRUE(r.path.empty());
  EXPECT_EQ(r.first_solution_iteration, -1);
  EXPECT_EQ(metric_value(m, "path_vertices"), 0);
  EXPECT_EQ(metric_value(m, "first_solution_iteration"), 0);
  EXPECT_GT(metric_value(m, "added_vertices"), 0);
  EXPECT_LT(metric_value(m, "added_vertices"), 1500);  // some iterations fail to extend
  p.max_iterations = 0;
  Rrt none(p);
  const PlanOutcome z = none.plan(p.start, *sampler, rng);
  const MetricValues mz = compute_run_metrics(p, none.tree(), z);
  EXPECT_EQ(z.iterations, 0);
  EXPECT_EQ(metric_value(mz, "tree_vertices"), 1);
  EXPECT_EQ(metric_value(mz, "connectivity"), 0.0);
}

TEST(Rrt, StartInsideTheGoalToleranceSucceedsWithoutIterating) {
  Scenario s = load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  const Problem p = setup.problem(s, s.goal);
  auto sampler = sampler_spec("uniform").make({&s.space, s.goal, s.planner.goal_bias, nullptr, Json::object()});
  Rrt rrt(p);
  Rng rng(1);
  const PlanOutcome r = rrt.plan(p.start, *sampler, rng);
  const MetricValues m = compute_run_metrics(p, rrt.tree(), r);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(metric_value(m, "path_vertices"), 1);
  EXPECT_EQ(metric_value(m, "path_length_m"), 0.0);
}

TEST(Rrt, HotLoopAllocatesNothing) {
  const Scenario s = unreachable(load_or_die("scenarios/task1.json"));
  const ScenarioSetup setup = build_setup(s);
  auto sampler = sampler_spec("uniform").make({&s.space, s.goal, s.planner.goal_bias, nullptr, Json::object()});
  Rrt rrt(setup.problem(s));
  Rng rng(3);
  const long before = testing::allocation_count();
  const PlanOutcome r = rrt.plan(s.start, *sampler, rng);
  EXPECT_EQ(testing::allocation_count() - before, 0) << "allocations during a " << r.iterations << "-iteration run";
  EXPECT_EQ(r.iterations, s.planner.max_iterations);
}

TEST(Samplers, UniformStaysInBoundsAndCoversThem) {
  const Scenario s = load_or_die("scenarios/task1.json");
  auto sampler = sampler_spec("uniform").make({&s.space, s.goal, 0.05, nullptr, Json::object()});
  Rng rng(9);
  constexpr int kN = 100000, kBins = 10;
  std::vector<std::array<int, kBins>> counts(3, std::array<int, kBins>{});
  for (int k = 0; k < kN; ++k) {
    const State x = sampler->sample(rng);
    for (int i = 0; i < 3; ++i) {
      ASSERT_GE(x[i], s.space.lower[i]);
      ASSERT_LE(x[i], s.space.upper[i]);
      const int b = std::min(kBins - 1, static_cast<int>((x[i] - s.space.lower[i]) / (s.space.upper[i] - s.space.lower[i]) * kBins));
      ++counts[i][b];
    }
  }
  // Chi-square with 9 degrees of freedom: 27.9 is the 0.999 quantile.
  for (int i = 0; i < 3; ++i) {
    double chi2 = 0;
    for (int c : counts[i]) chi2 += (c - kN / kBins) * (c - kN / kBins) / double(kN / kBins);
    EXPECT_LT(chi2, 27.9) << "coordinate " << i;
  }
}

TEST(Samplers, GoalBiasDrawsTheGoalWithItsProbability) {
  const Scenario s = load_or_die("scenarios/task1.json");
  for (double p : {0.0, 0.05, 0.3, 1.0}) {
    auto sampler = sampler_spec("goal-bias").make({&s.space, s.goal, p, nullptr, Json::object()});
    Rng rng(10);
    constexpr int kN = 100000;
    int goals = 0;
    for (int k = 0; k < kN; ++k) goals += sampler->sample(rng) == s.goal;
    const double sd = std::sqrt(p * (1 - p) / kN);
    EXPECT_NEAR(goals / double(kN), p, 5 * sd + 1e-12) << "p = " << p;
  }
}

}  // namespace
}  // namespace rrtbench

