// rrtbench describe: everything a picture of a scenario needs, resolved by the core (bounds,
// obstacles, footprint corners at every drawn pose, the random-query starts), as one JSON
// object, so that scripts/render_scenario.py never re-implements scenario semantics.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "core/hashing.h"
#include "core/scenario.h"
#include "runner/args.h"
#include "runner/scenario_arg.h"

namespace rrtbench::cli {
namespace {

OrderedJson point_json(double x, double y) { return OrderedJson::array({x, y}); }

OrderedJson state_array(const StateSpace& space, const State& s) {
  OrderedJson a = OrderedJson::array();
  for (int i = 0; i < space.dim; ++i) a.push_back(s[i]);
  return a;
}

// The footprint's corners at a state (x, y, theta are coordinates 0, 1, 2, as the planner's
// validity check assumes), counter-clockwise from rear right.
OrderedJson corners_json(const World& world, const State& s) {
  OrderedJson a = OrderedJson::array();
  for (const Vec2& c : world.footprint_corners(s[0], s[1], s[2])) a.push_back(point_json(c.x, c.y));
  return a;
}

const char* distribution_name(StartDistribution d) {
  return d == StartDistribution::kUniform ? "uniform" : "gaussian";
}

const char* integrator_name(Integrator i) { return i == Integrator::kExact ? "exact" : "rk4"; }

}  // namespace

int describe_command(const std::vector<std::string>& argv) {
  const Args args(argv, {"scenario"});
  no_positional(args);
  const Scenario s = load_scenario_or_throw(args.required("scenario"));
  const ScenarioSetup setup = build_setup(s);
  const World& world = *setup.world;
  const std::vector<State> starts = random_query_starts(s, setup);  // throws: exit 2

  const std::string hash = hash_hex(s.content_hash);
  OrderedJson j;
  j["name"] = s.name;
  j["description"] = s.description;
  j["file"] = s.file;
  j["scenario_hash"] = hash;

  OrderedJson obstacles = OrderedJson::array();
  for (std::size_t k = 0; k < s.obstacles.size(); ++k) {
    OrderedJson polygon = OrderedJson::array();
    for (const Vec2& p : s.obstacles[k].polygon) polygon.push_back(point_json(p.x, p.y));
    obstacles.push_back({{"name", s.obstacle_names[k]}, {"polygon_m", polygon}});
  }
  const Rect& b = s.world_bounds;
  j["world"] = {{"bounds_m", {{"min", point_json(b.min_x, b.min_y)}, {"max", point_json(b.max_x, b.max_y)}}},
                {"obstacles", obstacles}};
  j["robot"] = {{"length_m", s.footprint.length_m},
                {"width_m", s.footprint.width_m},
                {"rear_overhang_m", s.footprint.rear_overhang_m}};
  j["model"] = {{"type", s.model.type}, {"input_count", s.model.inputs.size()}};

  OrderedJson is_angle = OrderedJson::array();
  for (int i = 0; i < s.space.dim; ++i) is_angle.push_back(static_cast<bool>(s.space.is_angle[i]));
  j["state_space"] = {{"names", s.space.names},
                      {"is_angle", is_angle},
                      {"lower", state_array(s.space, s.space.lower)},
                      {"upper", state_array(s.space, s.space.upper)}};

  j["start"] = state_to_json(s.space, s.start);
  j["goal"] = state_to_json(s.space, s.goal);
  j["start_footprint_m"] = corners_json(world, s.start);
  j["goal_footprint_m"] = corners_json(world, s.goal);

  OrderedJson random_starts = OrderedJson::array();
  for (const State& x : starts)
    random_starts.push_back({{"state", state_to_json(s.space, x)}, {"footprint_m", corners_json(world, x)}});
  j["random_queries"] = {{"distribution", distribution_name(s.random_queries.distribution)},
                         {"spread", state_to_json(s.space, s.random_queries.spread)},
                         {"count", s.random_queries.count},
                         {"seed", s.random_queries.seed},
                         {"starts", random_starts}};

  j["planner"] = {{"step_s", s.model.step.step_s},
                  {"substeps", s.model.step.substeps},
                  {"integrator", integrator_name(s.model.step.integrator)},
                  {"max_iterations", s.planner.max_iterations},
                  // null: no time limit (JSON has no infinity)
                  {"time_limit_s", std::isfinite(s.planner.time_limit_s) ? OrderedJson(s.planner.time_limit_s) : OrderedJson()},
                  {"goal_tolerance", state_to_json(s.space, s.planner.goal_tolerance)},
                  {"goal_bias", s.planner.goal_bias}};
  OrderedJson metric = {{"type", s.metric_type}};
  for (const auto& [name, value] : s.metric_params) metric[name] = value;
  j["metric"] = metric;
  j["collection"] = {{"construction_queries", s.collection.construction_queries},
                     {"tests", s.collection.tests}};

  std::cout << j.dump() << "\n";
  return 0;
}

}  // namespace rrtbench::cli
