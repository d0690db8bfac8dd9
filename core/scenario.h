#pragma once
// A scenario file holds everything a run needs (schema: scenarios/README.md). Loading
// validates all of it and reports every problem with its file and JSON pointer; a Scenario
// that loaded is safe to build (no Box2D assert can fire on it).
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "core/json_reader.h"
#include "core/metric.h"
#include "core/models/model.h"
#include "core/planning/problem.h"
#include "core/world.h"

namespace rrtbench {

struct PlannerConfig {
  int max_iterations = 10000;
  double time_limit_s = std::numeric_limits<double>::infinity();  // per run, s; infinite for none
  State goal_tolerance{};      // per coordinate, > 0
  double goal_bias = 0.05;     // MSL's GoalProb
  /// The planners' own sections, /planner/NAME, validated by the planner's spec when loaded.
  std::map<std::string, Json> sections;
};

enum class StartDistribution { kUniform, kGaussian };

/// Random queries: the goal stays, the start is drawn around the construction start.
/// uniform: start_i + U(-spread_i, spread_i); gaussian: start_i + N(0, spread_i^2). Draws that
/// leave the bounds or collide are redrawn.
struct RandomQueryConfig {
  int count = 10;
  std::uint64_t seed = 1;
  StartDistribution distribution = StartDistribution::kUniform;
  State spread{};  // half-width (uniform) or standard deviation (gaussian), >= 0
};

/// Algorithm 1's parameters (Table 1): construction queries x tests each, and the histograms
/// built from the collected samples S. Construction query 0 starts at the scenario's start;
/// queries 1.. start from the random-query distribution drawn with `seed` (not the random
/// queries' own seed, so the learned distribution never sees the evaluation starts).
struct CollectionConfig {
  /// construction_queries * tests at most: every collection run's outcome is held in memory.
  static constexpr long long kMaxRuns = 1'000'000;
  int construction_queries = 1;
  int tests = 20;
  std::uint64_t seed = 1;
  int bins = 10;        // per dimension, C-PDF (the paper: 10)
  int joint_bins = 10;  // per dimension of the joint histogram, C*-PDF
};

/// A scenario's name names files and CSV fields: [A-Za-z0-9_.-]{1,64}, not "." or "..".
inline constexpr std::size_t kMaxNameLength = 64;
bool is_safe_name(const std::string& name);

struct Scenario {
  std::string name;
  std::string description;
  std::string file;                  // where it was loaded from
  std::uint64_t content_hash = 0;    // FNV-1a of the file's bytes
  Rect world_bounds;
  std::vector<Obstacle> obstacles;
  std::vector<std::string> obstacle_names;
  FootprintDef footprint;
  ModelConfig model;
  StateSpace space;
  std::string metric_type;
  MetricParams metric_params;
  PlannerConfig planner;
  State start{};
  State goal{};
  RandomQueryConfig random_queries;
  CollectionConfig collection;
};

struct ScenarioLoad {
  std::optional<Scenario> scenario;  // set only when diagnostics is empty
  Diagnostics diagnostics;
};

ScenarioLoad load_scenario_file(const std::string& path);
ScenarioLoad load_scenario_text(const std::string& text, const std::string& file);

/// The objects a run plans against, built from a loaded scenario.
struct ScenarioSetup {
  std::unique_ptr<Model> model;
  std::unique_ptr<World> world;
  Metric metric;
  /// The problem for a start state (the construction query's by default).
  Problem problem(const Scenario& s, const std::optional<State>& start = std::nullopt) const;
};

ScenarioSetup build_setup(const Scenario& s);

/// The random queries' start states, reproducible from random_queries.seed. Throws
/// std::runtime_error when no valid start is found around the construction start.
std::vector<State> random_query_starts(const Scenario& s, const ScenarioSetup& setup);

/// `count` starts from the random-query start distribution, drawn with `seed`.
std::vector<State> draw_starts(const Scenario& s, const ScenarioSetup& setup, int count,
                               std::uint64_t seed);

/// Formats a state as {"x_m": ..., ...} in the model's coordinate names.
OrderedJson state_to_json(const StateSpace& space, const State& s);

}  // namespace rrtbench
