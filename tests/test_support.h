#pragma once
// Shared by the tests: loading the committed scenarios, hashing trees.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/planning/planner.h"
#include "core/planning/tree.h"
#include "core/random.h"
#include "core/samplers/sampler.h"
#include "core/scenario.h"

namespace rrtbench::testing {

inline std::string source_path(const std::string& relative) {
  return std::string(RRTBENCH_SOURCE_DIR) + "/" + relative;
}

inline Scenario load_or_die(const std::string& relative) {
  ScenarioLoad load = load_scenario_file(source_path(relative));
  std::string errors;
  for (const auto& d : load.diagnostics) errors += d.str() + "\n";
  if (!load.scenario) throw std::runtime_error("cannot load " + relative + ":\n" + errors);
  return *load.scenario;
}

/// A committed file's text (relative to the source tree); throws when it cannot be read.
inline std::string read_source_file(const std::string& relative) {
  std::ifstream in(source_path(relative));
  if (!in) throw std::runtime_error("cannot read " + relative);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// A sampler that has gone wrong: every draw is NaN.
class NanSampler final : public Sampler {
 public:
  State sample(Rng&) override {
    State x{};
    x.fill(std::numeric_limits<double>::quiet_NaN());
    return x;
  }
};

/// A file's text, "" when it cannot be read (a test's own output that was not written).
inline std::string file_text(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// DIR/runs.csv with its last column (time_s) cut from every line: what must not change
/// between runs of the same plan.
inline std::string runs_without_time(const std::string& dir) {
  std::ifstream in(dir + "/runs.csv");
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

/// tests/data/good/fixture.json's text with a goal tolerance of 1e-9 (no run can succeed, so
/// its collection finds no S) and `tests` collection tests.
inline std::string fixture_that_never_succeeds(int tests) {
  std::string text = read_source_file("tests/data/good/fixture.json");
  const std::string tol = R"("goal_tolerance": {"x_m": 0.05, "y_m": 0.05, "theta_rad": 0.2})";
  const std::string runs = R"("tests": 20)";
  if (text.find(tol) == std::string::npos || text.find(runs) == std::string::npos)
    throw std::runtime_error("tests/data/good/fixture.json no longer has the tolerance and tests it had");
  text.replace(text.find(tol), tol.size(), R"("goal_tolerance": {"x_m": 1e-9, "y_m": 1e-9, "theta_rad": 1e-9})");
  text.replace(text.find(runs), runs.size(), R"("tests": )" + std::to_string(tests));
  return text;
}

/// Tasks 1-3's state space: (x, y, theta) in [0, 1.8] x [0, 1.125] x [-pi, pi].
inline StateSpace task1_space() {
  StateSpace s;
  s.dim = 3;
  s.names = {"x_m", "y_m", "theta_rad"};
  s.is_angle = {false, false, true};
  s.lower = {0.0, 0.0, -std::numbers::pi};
  s.upper = {1.8, 1.125, std::numbers::pi};
  return s;
}

/// Task 5's state space: (x, y, theta, Vx, Vy, r), theta an angle.
inline StateSpace task5_space() {
  StateSpace s;
  s.dim = 6;
  s.names = {"x_m", "y_m", "theta_rad", "vx_mps", "vy_mps", "r_radps"};
  s.is_angle = {false, false, true, false, false, false};
  s.lower = {0.0, 0.0, -std::numbers::pi, -0.1, -0.1, -0.5};
  s.upper = {1.2, 5.0, std::numbers::pi, 0.5, 0.5, 0.5};
  return s;
}

/// The dynamic metric with these weights, on task 5's space unless told.
inline Metric dynamic_metric(double x_weight, double y_weight, double heading_weight, double velocity_weight,
                             double yaw_rate_weight, const StateSpace& space = task5_space()) {
  return builtin_metrics().at("dynamic").build({{"x_weight", x_weight},
                                                {"y_weight", y_weight},
                                                {"heading_weight", heading_weight},
                                                {"velocity_weight", velocity_weight},
                                                {"yaw_rate_weight", yaw_rate_weight}},
                                               space);
}

/// A printed run record without its time fields, which differ from run to run.
inline nlohmann::json record_without_time(const std::string& line) {
  nlohmann::json j = nlohmann::json::parse(line);
  j.erase("time_s");
  j.erase("iterations_per_s");
  return j;
}

/// Two runs' outcomes are the same but for their time.
inline void expect_same_run(const PlanOutcome& a, const PlanOutcome& b) {
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.goal_vertex, b.goal_vertex);
  EXPECT_EQ(a.goal_distance, b.goal_distance);
  EXPECT_EQ(a.collision_checks, b.collision_checks);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.first_path, b.first_path);
  EXPECT_EQ(a.first_solution_iteration, b.first_solution_iteration);
}

/// FNV-1a over the bytes of every vertex's state, parent, input and sample.
inline std::uint64_t tree_hash(const Tree& t) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  auto mix = [&](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= b[i];
      h *= 0x100000001b3ULL;
    }
  };
  for (int v = 0; v < t.size(); ++v) {
    mix(t.state[v].data(), sizeof(State));
    mix(&t.parent[v], sizeof(int));
    mix(&t.input[v], sizeof(int));
    mix(t.sample[v].data(), sizeof(State));
  }
  return h;
}

}  // namespace rrtbench::testing
