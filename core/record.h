#pragma once
// One run's record: what was planned (scenario, planner, sampler with its options, seed, start)
// and what came out (the planner's outcome and the run metrics computed from it).
#include <cstdint>
#include <limits>
#include <string>

#include "core/json_reader.h"
#include "core/planning/planner.h"
#include "core/run_metrics/run_metric.h"

namespace rrtbench {

struct RunRecord {
  std::string planner = "rrt";  // registry name
  std::string implementation;   // a peer library's planner (rrtbench-ompl); empty for ours
  std::string sampling;         // a peer planner's source of x_rand; empty for ours
  std::string success_rule = kMslNearestVertexRule;
  std::string scenario;
  std::uint64_t scenario_hash = 0;
  std::string sampler;
  std::string distribution;     // the learned samplers' distribution file
  Json sampler_params = Json::object();  // the sampler's resolved parameters
  Json sampler_counters = Json::object();  // Sampler::counters() after the run
  std::uint64_t seed = 0;
  int query = -1;  // index of the random query, -1 for the construction query or a given start
  int trial = -1;
  State start{};
  State goal{};
  double time_limit_s = std::numeric_limits<double>::infinity();  // the problem's
  PlanOutcome outcome;
  MetricValues metrics;  // compute_run_metrics of the run
};

/// The record as JSON: the identity, then every run metric by its column name, then the vertex
/// nearest the goal and its distance; time fields are "time_s" and "iterations_per_s" only, and
/// "timed_out" beside "time_limit_s" when the run had a time limit.
OrderedJson record_to_json(const RunRecord& r, const StateSpace& space);

}  // namespace rrtbench
