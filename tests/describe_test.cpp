// rrtbench describe: the JSON a picture is drawn from, checked against the core it comes from.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "shell_run.h"
#include "test_support.h"

namespace {

using nlohmann::json;
using rrtbench::testing::load_or_die;
using rrtbench::testing::source_path;

using CliRun = rrtbench::testing::ShellRun;

CliRun run(const std::string& args) { return rrtbench::testing::run_rrtbench(args); }

// Corners as [[x, y], ...] equal the core's, exactly (the JSON numbers round-trip).
void expect_corners(const json& j, const std::vector<rrtbench::Vec2>& corners, const std::string& what) {
  ASSERT_TRUE(j.is_array()) << what;
  ASSERT_EQ(j.size(), corners.size()) << what;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    EXPECT_EQ(j[k][0].get<double>(), corners[k].x) << what << " corner " << k;
    EXPECT_EQ(j[k][1].get<double>(), corners[k].y) << what << " corner " << k;
  }
}

void expect_state(const json& j, const rrtbench::StateSpace& space, const rrtbench::State& s,
                  const std::string& what) {
  ASSERT_TRUE(j.is_object()) << what;
  EXPECT_EQ(j.size(), static_cast<std::size_t>(space.dim)) << what;
  for (int i = 0; i < space.dim; ++i) EXPECT_EQ(j.at(space.names[i]).get<double>(), s[i]) << what << " " << space.names[i];
}

class DescribeTask1 : public ::testing::Test {
 protected:
  void SetUp() override {
    r_ = run("describe --scenario " + source_path("scenarios/task1.json"));
    ASSERT_EQ(r_.status, 0) << r_.err;
    j_ = json::parse(r_.out);
  }
  CliRun r_;
  json j_;
};

TEST_F(DescribeTask1, HasEveryFieldAPictureNeeds) {
  for (const char* key : {"name", "description", "world", "robot", "state_space", "start", "goal", "start_footprint_m",
                          "goal_footprint_m", "random_queries", "planner", "metric"})
    EXPECT_TRUE(j_.contains(key)) << key;
  EXPECT_EQ(j_["name"], "task1");
  for (const char* key : {"bounds_m", "obstacles"}) EXPECT_TRUE(j_["world"].contains(key)) << key;
  for (const char* key : {"names", "lower", "upper"}) EXPECT_TRUE(j_["state_space"].contains(key)) << key;
  for (const char* key : {"distribution", "spread", "count", "starts"}) EXPECT_TRUE(j_["random_queries"].contains(key)) << key;
  for (const char* key : {"step_s", "substeps", "goal_tolerance"}) EXPECT_TRUE(j_["planner"].contains(key)) << key;
  EXPECT_EQ(j_["state_space"]["names"], json::array({"x_m", "y_m", "theta_rad"}));
  EXPECT_EQ(j_["start_footprint_m"].size(), 4u);
}

TEST_F(DescribeTask1, AgreesWithTheCore) {
  const rrtbench::Scenario s = load_or_die("scenarios/task1.json");
  const rrtbench::ScenarioSetup setup = rrtbench::build_setup(s);
  EXPECT_EQ(j_["name"], s.name);
  EXPECT_EQ(j_["description"], s.description);
  const json& bounds = j_["world"]["bounds_m"];
  EXPECT_EQ(bounds["min"], json::array({s.world_bounds.min_x, s.world_bounds.min_y}));
  EXPECT_EQ(bounds["max"], json::array({s.world_bounds.max_x, s.world_bounds.max_y}));
  ASSERT_EQ(j_["world"]["obstacles"].size(), s.obstacles.size());
  for (std::size_t k = 0; k < s.obstacles.size(); ++k) {
    const json& o = j_["world"]["obstacles"][k];
    EXPECT_EQ(o["name"], s.obstacle_names[k]);
    expect_corners(o["polygon_m"], s.obstacles[k].polygon, "obstacle " + std::to_string(k));
  }
  expect_state(json::object({{"x_m", j_["state_space"]["lower"][0]}, {"y_m", j_["state_space"]["lower"][1]},
                             {"theta_rad", j_["state_space"]["lower"][2]}}),
               s.space, s.space.lower, "lower bounds");
  expect_state(json::object({{"x_m", j_["state_space"]["upper"][0]}, {"y_m", j_["state_space"]["upper"][1]},
                             {"theta_rad", j_["state_space"]["upper"][2]}}),
               s.space, s.space.upper, "upper bounds");
  EXPECT_EQ(j_["planner"]["step_s"].get<double>(), s.model.step.step_s);
  EXPECT_EQ(j_["planner"]["substeps"].get<int>(), s.model.step.substeps);
  EXPECT_EQ(j_["random_queries"]["distribution"],
            s.random_queries.distribution == rrtbench::StartDistribution::kUniform ? "uniform" : "gaussian");
  expect_state(j_["start"], s.space, s.start, "start");
  expect_state(j_["goal"], s.space, s.goal, "goal");
  expect_corners(j_["start_footprint_m"], setup.world->footprint_corners(s.start[0], s.start[1], s.start[2]), "start");
  expect_corners(j_["goal_footprint_m"], setup.world->footprint_corners(s.goal[0], s.goal[1], s.goal[2]), "goal");
  expect_state(j_["random_queries"]["spread"], s.space, s.random_queries.spread, "spread");
  expect_state(j_["planner"]["goal_tolerance"], s.space, s.planner.goal_tolerance, "goal tolerance");

  const std::vector<rrtbench::State> starts = rrtbench::random_query_starts(s, setup);
  const json& js = j_["random_queries"]["starts"];
  EXPECT_EQ(j_["random_queries"]["count"].get<int>(), s.random_queries.count);
  ASSERT_EQ(js.size(), starts.size());
  for (std::size_t q = 0; q < starts.size(); ++q) {
    const std::string what = "random start " + std::to_string(q);
    expect_state(js[q]["state"], s.space, starts[q], what);
    expect_corners(js[q]["footprint_m"], setup.world->footprint_corners(starts[q][0], starts[q][1], starts[q][2]), what);
  }
}

TEST(Describe, BadScenarioOrArgumentsExitTwoWithAClearMessage) {
  struct Case {
    std::string args, message;
  };
  const std::string bad = source_path("tests/data/bad/goal_in_collision.json");
  for (const Case& c : {Case{"describe --scenario " + bad, bad + ": /query/goal"},
                        Case{"describe --scenario /nonexistent.json", "/nonexistent.json: /: cannot open file"},
                        Case{"describe", "missing required option --scenario"},
                        Case{"describe --scenario " + source_path("scenarios/task1.json") + " extra",
                             "unexpected argument \"extra\""},
                        Case{"describe --bogus 1", "unknown option --bogus"}}) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
}

}  // namespace
