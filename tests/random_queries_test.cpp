#include <gtest/gtest.h>

#include <cmath>

#include "test_support.h"

namespace rrtbench {
namespace {

TEST(RandomQueries, AreReproducibleValidAndAroundTheConstructionStart) {
  const Scenario s = testing::load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  const auto a = random_query_starts(s, setup);
  ASSERT_EQ(static_cast<int>(a.size()), s.random_queries.count);
  EXPECT_EQ(a, random_query_starts(s, setup));
  const Problem p = setup.problem(s);
  for (const State& x : a) {
    EXPECT_TRUE(state_valid(p, x));
    for (int i = 0; i < s.space.dim; ++i) {
      const double d = s.space.is_angle[i] ? angle_distance(x[i], s.start[i]) : std::fabs(x[i] - s.start[i]);
      EXPECT_LE(d, s.random_queries.spread[i] + 1e-12);
    }
  }
  Scenario other = s;
  other.random_queries.seed += 1;
  EXPECT_NE(a, random_query_starts(other, setup));
}

TEST(RandomQueries, FailClearlyWhenNoValidStartExists) {
  Scenario s = testing::load_or_die("scenarios/task1.json");
  s.start = {0.0, 0.0, 0.0};  // the footprint leaves the world, and there is no spread to escape
  s.random_queries.spread = {};
  const ScenarioSetup setup = build_setup(s);
  EXPECT_THROW(random_query_starts(s, setup), std::runtime_error);
}

}  // namespace
}  // namespace rrtbench
