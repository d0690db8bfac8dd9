// Statistical regression tests on the committed scenarios: U-PDF solves each construction
// query at the rate measured when the scenario was calibrated. A change that moves the success
// rate (planner semantics, model, collision, scenario geometry) fails here.
#include <gtest/gtest.h>

#include <cmath>

#include "core/planning/rrt.h"
#include "core/samplers/sampler_registry.h"
#include "test_support.h"

namespace rrtbench {
namespace {

struct Expectation {
  const char* scenario;
  int seeds;             // seeds 1..seeds are run
  double measured_rate;  // over seeds 1..200 when calibrated
};

// Measured with `rrtbench plan --scenario scenarios/taskN.json --sampler uniform --seed S`
// for S = 1..200 (see docs/FIDELITY.md). Bounds: 3.5 binomial standard deviations of a
// `seeds`-run rate around the measured one.
constexpr Expectation kExpectations[] = {
    {"scenarios/task1.json", 60, 48 / 200.0},
    {"scenarios/task2.json", 60, 98 / 200.0},
    {"scenarios/task3.json", 60, 100 / 200.0},
    {"scenarios/task4.json", 60, 35 / 200.0},
};

void PrintTo(const Expectation& e, std::ostream* os) { *os << e.scenario; }

class ConstructionQuery : public ::testing::TestWithParam<Expectation> {};

TEST_P(ConstructionQuery, StartAndGoalAreValidStates) {
  const Scenario s = testing::load_or_die(GetParam().scenario);
  const ScenarioSetup setup = build_setup(s);
  const Problem p = setup.problem(s);
  EXPECT_TRUE(state_valid(p, s.start));
  EXPECT_TRUE(state_valid(p, s.goal));
}

TEST_P(ConstructionQuery, UniformSolvesItAtTheMeasuredRate) {
  const Expectation e = GetParam();
  const Scenario s = testing::load_or_die(e.scenario);
  const ScenarioSetup setup = build_setup(s);
  auto sampler = sampler_spec("uniform").make({&s.space, s.goal, s.planner.goal_bias, nullptr, Json::object()});
  Rrt rrt(setup.problem(s));
  int solved = 0;
  for (int seed = 1; seed <= e.seeds; ++seed) {
    Rng rng(seed);
    solved += rrt.plan(s.start, *sampler, rng).success;
  }
  const double sd = std::sqrt(e.measured_rate * (1 - e.measured_rate) / e.seeds);
  const double rate = static_cast<double>(solved) / e.seeds;
  EXPECT_GE(rate, e.measured_rate - 3.5 * sd) << solved << " of " << e.seeds;
  EXPECT_LE(rate, e.measured_rate + 3.5 * sd) << solved << " of " << e.seeds;
  EXPECT_GT(solved, 0);
}

INSTANTIATE_TEST_SUITE_P(Tasks, ConstructionQuery, ::testing::ValuesIn(kExpectations),
                         [](const auto& info) {
                           std::string name = info.param.scenario;
                           name = name.substr(name.rfind('/') + 1);
                           return name.substr(0, name.find('.'));
                         });

}  // namespace
}  // namespace rrtbench
