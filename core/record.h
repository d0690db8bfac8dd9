#pragma once
// One run's record: what was planned (scenario, sampler, seed, start) and what came out.
#include <cstdint>
#include <string>

#include "core/json_reader.h"
#include "core/rrt.h"

namespace rrtbench {

/// MSL's rule: success is tested on the vertex nearest the goal under the metric only.
inline constexpr const char* kSuccessRule = "msl_nearest_vertex";

struct RunRecord {
  std::string planner;   // empty for rrtbench's own; a peer planner names itself (rrtbench-ompl)
  std::string sampling;  // a peer planner's source of x_rand; empty for rrtbench's own
  std::string success_rule = kSuccessRule;
  std::string scenario;
  std::uint64_t scenario_hash = 0;
  std::string sampler;
  std::string distribution;  // custom samplers: the distribution file, its draw method, its mix
  std::string draw;
  double uniform_mix = 0.0;
  std::uint64_t seed = 0;
  int query = -1;  // index of the random query, -1 for the construction query or a given start
  int trial = -1;
  State start{};
  State goal{};
  PlanResult result;
};

/// The record as JSON; time fields are "time_s" and "iterations_per_s" only.
OrderedJson record_to_json(const RunRecord& r, const StateSpace& space);

}  // namespace rrtbench
