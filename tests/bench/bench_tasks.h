#pragma once
// The task scenarios as the benchmarks use them, and trees grown on them by the real planner.
//
// A task is scenarios/taskN.json loaded through load_scenario_file + build_setup with a goal
// tolerance of 1e-9 on every coordinate, so no run succeeds and every run grows its tree over
// the whole iteration budget. A grown tree is Rrt::plan's (U-PDF, seed 1) with a budget large
// enough for the vertices asked for: the planner only appends, so its first k vertices are
// exactly the tree it had when it reached k vertices.
#include <algorithm>
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/planning/rrt.h"
#include "core/random.h"
#include "core/samplers/uniform_sampler.h"
#include "core/scenario.h"

namespace rrtbench::bench {

/// Never moved once built: problem points into scenario and setup.
struct BenchTask {
  Scenario scenario;
  ScenarioSetup setup;
  Problem problem;
  std::string error;  // non-empty when the scenario did not load
};

inline constexpr int kMaxTask = 5;

/// Task n in [1, kMaxTask], loaded once.
inline const BenchTask& bench_task(int n) {
  static std::array<std::unique_ptr<BenchTask>, kMaxTask + 1> tasks;
  if (!tasks[n]) {
    tasks[n] = std::make_unique<BenchTask>();
    BenchTask& t = *tasks[n];
    const std::string path = std::string(RRTBENCH_SOURCE_DIR) + "/scenarios/task" + std::to_string(n) + ".json";
    ScenarioLoad load = load_scenario_file(path);
    if (!load.scenario) {
      t.error = "cannot load " + path;
      for (const Diagnostic& d : load.diagnostics) t.error += "\n  " + d.str();
      return t;
    }
    t.scenario = std::move(*load.scenario);
    for (int i = 0; i < t.scenario.space.dim; ++i) t.scenario.planner.goal_tolerance[i] = 1e-9;
    t.setup = build_setup(t.scenario);
    t.problem = t.setup.problem(t.scenario);
  }
  return *tasks[n];
}

/// The vertices, in insertion order, of a tree the planner grew on task n with at least
/// `vertices` of them; empty when the task did not load or a million iterations did not grow
/// that many (task 5's dynamic bicycle adds a vertex in well under 1 % of its iterations
/// once its tree has a few thousand). The largest tree grown per task is kept.
inline const std::vector<State>& grown_tree(int n, int vertices) {
  static std::map<int, std::vector<State>> trees;
  static const std::vector<State> none;
  std::vector<State>& kept = trees[n];
  if (static_cast<int>(kept.size()) >= vertices) return kept;
  const BenchTask& t = bench_task(n);
  if (!t.error.empty()) return none;
  Problem p = t.problem;
  for (p.max_iterations = std::max(2 * vertices, p.max_iterations);
       static_cast<int>(kept.size()) < vertices && p.max_iterations <= 1'000'000; p.max_iterations *= 2) {
    Rrt rrt(p);
    UniformSampler sampler(t.scenario.space);
    Rng rng(1);
    (void)rrt.plan(p.start, sampler, rng);
    if (rrt.tree().size() >= vertices) kept = rrt.tree().state;
  }
  return static_cast<int>(kept.size()) >= vertices ? kept : none;
}

}  // namespace rrtbench::bench
