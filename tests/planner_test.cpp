// The planner interface and registry: what every planner's public entry checks, and what a
// scenario may say about planners.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "core/planning/planner_registry.h"
#include "core/samplers/uniform_sampler.h"
#include "test_support.h"

namespace rrtbench {
namespace {

using testing::load_or_die;

std::string task1_text() {
  std::ifstream in(testing::source_path("scenarios/task1.json"));
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(PlannerRegistry, NamesItsPlannersAndRefusesOthersByName) {
  const auto& planners = builtin_planners();
  ASSERT_TRUE(planners.count("rrt"));
  EXPECT_EQ(planners.at("rrt").success_rule, kMslNearestVertexRule);
  EXPECT_FALSE(planners.at("rrt").needs_section);
  for (const auto& [name, spec] : planners) {
    EXPECT_EQ(spec.name, name);
    EXPECT_FALSE(spec.description.empty()) << name;
    EXPECT_TRUE(spec.build) << name;
    // A planner that needs a section must be able to validate one.
    if (spec.needs_section) {
      EXPECT_TRUE(spec.check_section) << name;
    }
  }
  EXPECT_EQ(&planner_spec("rrt"), &planners.at("rrt"));  // one immutable table
  try {
    (void)planner_spec("rrt*");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown planner \"rrt*\" (known: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rrt"), std::string::npos) << e.what();
  }
}

TEST(Planner, PlanRefusesAStartItCannotPlanFrom) {
  const Scenario s = load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  const Problem p = setup.problem(s);
  UniformSampler sampler(s.space);
  for (const auto& [name, spec] : builtin_planners()) {
    if (spec.needs_section && !s.planner.sections.count(name)) continue;
    const auto section = s.planner.sections.find(name);
    auto planner = spec.build(p, section == s.planner.sections.end() ? nullptr : &section->second);
    Rng rng(1);
    State nan = s.start;
    nan[1] = std::numeric_limits<double>::quiet_NaN();
    State outside = s.start;
    outside[0] = s.space.upper[0] + 0.1;
    const State in_obstacle{0.71, 0.3, 0.0};  // inside task 1's blocking box
    for (const State& bad : {nan, outside, in_obstacle}) {
      EXPECT_THROW((void)planner->plan(bad, sampler, rng), std::invalid_argument) << name;
    }
    // A refused start leaves the planner usable.
    const PlanOutcome r = planner->plan(s.goal, sampler, rng);
    EXPECT_TRUE(r.success) << name;
    EXPECT_EQ(r.iterations, 0) << name;
    EXPECT_EQ(planner->tree().size(), 1) << name;
  }
}

using testing::NanSampler;

TEST(Planner, ASampleAtNoFiniteDistanceIsAnErrorNotVertexMinusOne) {
  // The nearest-vertex search found no vertex and the planner read tree.state[-1] (a 1-vertex
  // tree in a Release build, a heap-buffer-overflow under ASan).
  const Scenario s = load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  const Problem p = setup.problem(s);
  NanSampler sampler;
  for (const auto& [name, spec] : builtin_planners()) {
    if (spec.needs_section && !s.planner.sections.count(name)) continue;
    const auto section = s.planner.sections.find(name);
    auto planner = spec.build(p, section == s.planner.sections.end() ? nullptr : &section->second);
    Rng rng(1);
    EXPECT_THROW((void)planner->plan(s.start, sampler, rng), std::domain_error) << name;
  }
}

TEST(Planner, ConstructionRefusesABrokenProblem) {
  const Scenario s = load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  Problem no_world = setup.problem(s);
  no_world.world = nullptr;
  EXPECT_THROW((void)planner_spec("rrt").build(no_world, nullptr), std::invalid_argument);
  Problem zero_tolerance = setup.problem(s);
  zero_tolerance.goal_tolerance[2] = 0.0;
  EXPECT_THROW((void)planner_spec("rrt").build(zero_tolerance, nullptr), std::invalid_argument);
  Problem huge = setup.problem(s);
  huge.max_iterations = std::numeric_limits<int>::max();
  EXPECT_THROW((void)planner_spec("rrt").build(huge, nullptr), std::invalid_argument);
}

TEST(PlannerTimeLimit, ConstructionRefusesALimitThatIsNotPositive) {
  const Scenario s = load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    Problem p = setup.problem(s);
    p.time_limit_s = bad;
    EXPECT_THROW((void)planner_spec("rrt").build(p, nullptr), std::invalid_argument) << bad;
  }
}

// Every planner: a run whose time is up stops on the next check, not at its iteration budget,
// says so, and replays exactly (without the limit) from the iterations it ran; a start in the
// goal succeeds however short the limit; a limit never reached changes nothing.
TEST(PlannerTimeLimit, ARunStopsWhenItsTimeIsUpAndReplaysFromItsIterations) {
  const Scenario s = load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  UniformSampler sampler(s.space);
  for (const auto& [name, spec] : builtin_planners()) {
    if (spec.needs_section && !s.planner.sections.count(name)) continue;
    SCOPED_TRACE(name);
    const auto section = s.planner.sections.find(name);
    const Json* params = section == s.planner.sections.end() ? nullptr : &section->second;
    auto run = [&](double limit_s, int max_iterations, const State& start, std::vector<State>* states,
                   bool reachable = true) {
      Problem p = setup.problem(s);
      p.time_limit_s = limit_s;
      if (!reachable) p.goal_tolerance.fill(1e-12);
      p.max_iterations = max_iterations;
      auto planner = spec.build(p, params);
      Rng rng(7);
      const PlanOutcome r = planner->plan(start, sampler, rng);
      if (states) *states = planner->tree().state;
      return r;
    };
    const double none = std::numeric_limits<double>::infinity();
    std::vector<State> unlimited_tree, far_tree;
    const PlanOutcome unlimited = run(none, s.planner.max_iterations, s.start, &unlimited_tree);
    EXPECT_FALSE(unlimited.timed_out);
    for (const double far_limit : {1e6, 1e12, 1e300}) {  // (past the clock's integer range too)
      const PlanOutcome far = run(far_limit, s.planner.max_iterations, s.start, &far_tree);
      EXPECT_FALSE(far.timed_out) << far_limit;
      EXPECT_EQ(far.iterations, unlimited.iterations) << far_limit;
      EXPECT_EQ(far_tree, unlimited_tree) << far_limit;
    }

    const PlanOutcome instant = run(1e-9, s.planner.max_iterations, s.start, nullptr);
    EXPECT_TRUE(instant.timed_out);
    EXPECT_FALSE(instant.success);
    EXPECT_EQ(instant.iterations, 0);  // the clock is read before the first iteration
    const PlanOutcome at_goal = run(1e-9, s.planner.max_iterations, s.goal, nullptr);
    EXPECT_TRUE(at_goal.success);
    EXPECT_FALSE(at_goal.timed_out);

    // 2 ms of a budget that takes about a second, towards a goal no run reaches.
    constexpr int kBudget = 200'000;
    std::vector<State> cut_tree, replay_tree;
    const PlanOutcome cut = run(0.002, kBudget, s.start, &cut_tree, false);
    if (!cut.timed_out) {
      ADD_FAILURE() << "the whole budget of " << kBudget << " iterations ran within 2 ms";
      continue;
    }
    EXPECT_FALSE(cut.success);
    EXPECT_GT(cut.iterations, 0);
    EXPECT_LT(cut.iterations, kBudget);
    EXPECT_EQ(cut.iterations % Deadline::kIterationsPerCheck, 0);
    const PlanOutcome replay = run(none, cut.iterations, s.start, &replay_tree, false);
    EXPECT_FALSE(replay.timed_out);
    EXPECT_EQ(replay.iterations, cut.iterations);
    EXPECT_EQ(replay_tree, cut_tree);
  }
}

TEST(PlannerSections, APlannerWithoutParametersRefusesASectionAndUnknownKeysStayErrors) {
  std::string text = task1_text();
  const std::string anchor = "\"goal_bias\": 0.05";
  ASSERT_NE(text.find(anchor), std::string::npos);
  std::string with_rrt = text;
  with_rrt.replace(with_rrt.find(anchor), anchor.size(), anchor + ", \"rrt\": {\"step\": 1}");
  ScenarioLoad a = load_scenario_text(with_rrt, "t.json");
  ASSERT_EQ(a.diagnostics.size(), 1u);
  EXPECT_EQ(a.diagnostics[0].pointer, "/planner/rrt");
  EXPECT_NE(a.diagnostics[0].message.find("takes no parameters"), std::string::npos) << a.diagnostics[0].message;
  std::string unknown = text;
  unknown.replace(unknown.find(anchor), anchor.size(), anchor + ", \"prm\": {}");
  ScenarioLoad b = load_scenario_text(unknown, "t.json");
  ASSERT_EQ(b.diagnostics.size(), 1u);
  EXPECT_EQ(b.diagnostics[0].pointer, "/planner/prm");
}

}  // namespace
}  // namespace rrtbench
