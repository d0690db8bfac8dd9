#pragma once
// One run's result, the unit every command, table, journal and sink works with: what the run is
// (RunKey), how to replay it (seed, start), what it measured (the run metrics), and what the
// engine knew of it beyond runs.csv (RunDetail; none for a result read back from a file).
#include <compare>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "core/json_reader.h"
#include "core/planning/planner.h"
#include "core/run_metrics/run_metric.h"
#include "core/seeding.h"
#include "core/state.h"

namespace rrtbench::cli {

/// What a run is: every table, journal, shard and seed keys on this. `planner` and `sampler` are
/// the names a plan gives its configured components (a registry name for a plain entry).
struct RunKey {
  std::string task;  // the scenario's name, e.g. "task1"
  std::string variant = std::string(kBaseVariant);
  std::string planner = std::string(kDefaultPlanner);
  std::string sampler;
  int query = 0;  // -1: the scenario's own start (the construction query, or `plan --start`)
  int trial = 0;  // -1: a single run (`plan`)

  auto operator<=>(const RunKey&) const = default;
  /// "task1 base rrt uniform query 3 trial 2", for messages.
  std::string text() const;
  RunIdentity identity() const;
};

/// What the engine records of a run beyond runs.csv's columns: a single run's JSON record
/// (`plan`, `batch --out`) prints it.
struct RunDetail {
  std::string planner_component;  // the planner's registry name (RunKey::planner may be a configured name)
  std::string implementation;     // a peer library's planner (OMPL's); empty for ours
  std::string sampling;           // a peer planner's source of x_rand; empty for ours
  std::string success_rule = kMslNearestVertexRule;
  std::uint64_t scenario_hash = 0;
  std::string sampler_component;         // the sampler's registry name
  std::string distribution;              // the learned samplers' distribution file
  Json sampler_params = Json::object();  // the sampler's resolved parameters
  Json sampler_counters = Json::object();  // Sampler::counters() after the run
  State goal{};
  double time_limit_s = std::numeric_limits<double>::infinity();  // the problem's
  PlanOutcome outcome;
};

struct RunResult {
  RunKey key;
  std::uint64_t seed = 0;
  int dim = 0;  // coordinates in `start`
  State start{};
  MetricValues metrics;  // aligned with run_metrics()
  /// What the engine knew of the run beyond runs.csv: null for a result read back from a file,
  /// or one whose detail its command did not keep (RunEngine::run).
  std::shared_ptr<const RunDetail> detail;

  bool success() const;
  double metric(std::string_view column) const { return metric_value(metrics, column); }
};

/// The order results are written in: by RunKey.
inline bool run_order(const RunResult& a, const RunResult& b) { return a.key < b.key; }

/// The result as a single run's JSON record (its detail must be there): the identity, then every run metric by its column
/// name, then the vertex nearest the goal and its distance; time fields are "time_s" and
/// "iterations_per_s" only, and "timed_out" beside "time_limit_s" when the run had a time limit.
OrderedJson result_to_json(const RunResult& r, const StateSpace& space);

}  // namespace rrtbench::cli
