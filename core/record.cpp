#include "core/record.h"

#include <cmath>

#include "core/hashing.h"
#include "core/scenario.h"

namespace rrtbench {

OrderedJson record_to_json(const RunRecord& r, const StateSpace& space) {
  OrderedJson j;
  j["planner"] = r.planner;
  if (!r.implementation.empty()) j["implementation"] = r.implementation;
  if (!r.sampling.empty()) j["sampling"] = r.sampling;
  j["scenario"] = r.scenario;
  j["scenario_hash"] = hash_hex(r.scenario_hash);
  j["sampler"] = r.sampler;
  if (!r.distribution.empty()) j["distribution"] = r.distribution;
  for (const auto& [key, value] : r.sampler_params.items()) j[key] = value;
  if (!r.sampler_counters.empty()) j["sampler_counters"] = r.sampler_counters;
  j["seed"] = r.seed;
  if (r.query >= 0) j["query"] = r.query;
  if (r.trial >= 0) j["trial"] = r.trial;
  j["start"] = state_to_json(space, r.start);
  j["goal"] = state_to_json(space, r.goal);
  j["success_rule"] = r.success_rule;
  if (std::isfinite(r.time_limit_s)) {
    j["time_limit_s"] = r.time_limit_s;
    j["timed_out"] = r.outcome.timed_out;
  }
  const auto& metrics = run_metrics();
  for (std::size_t i = 0; i < metrics.size() && i < r.metrics.size(); ++i) {
    const double v = r.metrics[i];
    switch (metrics[i].kind) {
      case MetricKind::kBoolean: j[metrics[i].column] = v != 0.0; break;
      case MetricKind::kInteger: j[metrics[i].column] = static_cast<long long>(v); break;
      case MetricKind::kReal: j[metrics[i].column] = v; break;
    }
  }
  j["goal_vertex"] = r.outcome.goal_vertex;
  j["goal_distance"] = r.outcome.goal_distance;
  const double t = r.outcome.time_s;
  j["iterations_per_s"] = t > 0.0 ? r.outcome.iterations / t : 0.0;
  return j;
}

}  // namespace rrtbench
