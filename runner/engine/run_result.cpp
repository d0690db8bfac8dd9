#include "runner/engine/run_result.h"

#include <cmath>
#include <stdexcept>

#include "core/hashing.h"
#include "core/scenario.h"

namespace rrtbench::cli {

std::string RunKey::text() const {
  return task + " " + variant + " " + planner + " " + sampler + " query " + std::to_string(query) +
         " trial " + std::to_string(trial);
}

RunIdentity RunKey::identity() const {
  return RunIdentity{task, variant, planner, sampler, static_cast<std::uint64_t>(query),
                     static_cast<std::uint64_t>(trial)};
}

bool RunResult::success() const { return metric("success") != 0.0; }

OrderedJson result_to_json(const RunResult& r, const StateSpace& space) {
  if (!r.detail) throw std::logic_error(r.key.text() + ": a record needs the run's detail, which was not kept");
  const RunDetail& d = *r.detail;
  OrderedJson j;
  j["planner"] = r.key.planner;
  if (!d.planner_component.empty() && d.planner_component != r.key.planner) j["planner_component"] = d.planner_component;
  if (!d.implementation.empty()) j["implementation"] = d.implementation;
  if (!d.sampling.empty()) j["sampling"] = d.sampling;
  j["scenario"] = r.key.task;
  if (r.key.variant != kBaseVariant) j["variant"] = r.key.variant;
  j["scenario_hash"] = hash_hex(d.scenario_hash);
  j["sampler"] = r.key.sampler;
  if (!d.sampler_component.empty() && d.sampler_component != r.key.sampler) j["sampler_component"] = d.sampler_component;
  if (!d.distribution.empty()) j["distribution"] = d.distribution;
  for (const auto& [key, value] : d.sampler_params.items()) j[key] = value;
  if (!d.sampler_counters.empty()) j["sampler_counters"] = d.sampler_counters;
  j["seed"] = r.seed;
  if (r.key.query >= 0) j["query"] = r.key.query;
  if (r.key.trial >= 0) j["trial"] = r.key.trial;
  j["start"] = state_to_json(space, r.start);
  j["goal"] = state_to_json(space, d.goal);
  j["success_rule"] = d.success_rule;
  if (std::isfinite(d.time_limit_s)) {
    j["time_limit_s"] = d.time_limit_s;
    j["timed_out"] = d.outcome.timed_out;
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
  j["goal_vertex"] = d.outcome.goal_vertex;
  j["goal_distance"] = d.outcome.goal_distance;
  const double t = d.outcome.time_s;
  j["iterations_per_s"] = t > 0.0 ? d.outcome.iterations / t : 0.0;
  return j;
}

}  // namespace rrtbench::cli
