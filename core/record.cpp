#include "core/record.h"

#include <cstdio>

#include "core/scenario.h"

namespace rrtbench {

OrderedJson record_to_json(const RunRecord& r, const StateSpace& space) {
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(r.scenario_hash));
  const PlanResult& p = r.result;
  OrderedJson j;
  if (!r.planner.empty()) j["planner"] = r.planner;
  if (!r.sampling.empty()) j["sampling"] = r.sampling;
  j["scenario"] = r.scenario;
  j["scenario_hash"] = hash;
  j["sampler"] = r.sampler;
  if (!r.distribution.empty()) {
    j["distribution"] = r.distribution;
    j["draw"] = r.draw;
    j["uniform_mix"] = r.uniform_mix;
  }
  j["seed"] = r.seed;
  if (r.query >= 0) j["query"] = r.query;
  if (r.trial >= 0) j["trial"] = r.trial;
  j["start"] = state_to_json(space, r.start);
  j["goal"] = state_to_json(space, r.goal);
  j["success_rule"] = r.success_rule;
  j["success"] = p.success;
  j["iterations"] = p.iterations;
  j["tree_vertices"] = p.tree_vertices;
  j["added_vertices"] = p.added_vertices;
  j["connectivity"] = p.connectivity;
  j["path_vertices"] = p.path_vertices;
  j["path_length_m"] = p.path_length_m;
  j["goal_vertex"] = p.goal_vertex;
  j["goal_distance"] = p.goal_distance;
  j["collision_checks"] = p.collision_checks;
  j["time_s"] = p.time_s;
  j["iterations_per_s"] = p.time_s > 0.0 ? p.iterations / p.time_s : 0.0;
  return j;
}

}  // namespace rrtbench
