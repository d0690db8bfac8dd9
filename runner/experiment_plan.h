#pragma once
// An experiment plan (scenarios/experiments/*.json): which tasks, which planners (default
// ["rrt"]) and which samplers on each, each by registry name or configured (its parameters set,
// or swept), how many random queries and trials, the base seed, the learned samplers' default
// draw method, and per task its variants: the task's scenario as written
// ("base") and any number of others made from it (or from another scenario file, a layout) by
// overriding fields by JSON pointer, named one by one or as a grid ("sweep"). Validated whole,
// every variant as a scenario, before any run starts. Schema: docs/EXPERIMENTS.md.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/samplers/discrete_draw.h"
#include "core/json_reader.h"
#include "core/scenario.h"
#include "core/seeding.h"

namespace rrtbench::cli {

/// A sampler or planner as a plan configures it. Its runs are keyed by `name` (RunKey::sampler or
/// RunKey::planner, and so their seeds); `component` is the registry entry it builds; `params` are
/// its parameters. A plain name in the plan is {name, name, its defaults} (a planner's: {}).
struct ComponentConfig {
  std::string name;       // a safe name (is_safe_name), unique among the task's samplers / the plan's planners
  std::string component;  // registry name
  Json params = Json::object();  // samplers: resolved (SamplerSpec::resolve_params: every declared parameter, defaults filled in); planners: the overrides of /planner/COMPONENT given in the plan
};

/// The configs' names, in order.
std::vector<std::string> names(const std::vector<ComponentConfig>& configs);

/// Sampler `component`'s parameters from those an entry gives: every declared one, `draw`
/// (when declared and not given) the plan's. Throws std::invalid_argument as resolve_params.
Json sampler_params(const std::string& component, const Json& given, DrawMethod draw);

/// The section a configured planner builds with on `scenario`: /planner/COMPONENT with each of
/// the config's params replacing that key; nothing when there is neither.
std::optional<Json> planner_section(const ComponentConfig& planner, const Scenario& scenario);

/// One scenario a task's runs plan on. A run's identity names it (RunKey::variant); its seeds,
/// its collection and its distribution are its own.
struct PlanVariant {
  std::string name = std::string(kBaseVariant);  // a safe name (is_safe_name), unique in the task
  std::string scenario_file;  // the file it is made from, resolved against the plan's directory
  Json overrides = Json::object();  // JSON pointer -> value, applied to that file; {} for base
  /// What the variant varies and to what, for studies that group variants: the plan's "factor"
  /// and "level", or a one-pointer sweep's label and value; else the name. "" for base.
  std::string factor;
  Json level = "";
  /// The task's samplers this variant is run with, in the task's order: all of them unless the
  /// plan names some (e.g. not the learned ones where Algorithm 1 finds no path).
  std::vector<ComponentConfig> samplers;
  bool runs_sampler(const std::string& name) const;  // by config name
  /// Every variant but base: the scenario file it amounts to (the file with the overrides, named
  /// as the task's base scenario), whose bytes give scenario.content_hash; `reproduce` writes it
  /// into DIR/variants/NAME/, where `rrtbench plan --scenario` replays the variant's runs.
  std::string text;
  Scenario scenario;  // named as the base scenario, so a task's variants group under one name
  bool is_base() const { return name == kBaseVariant; }
};

struct PlanTask {
  int task = 0;                       // the paper's task number
  std::vector<PlanVariant> variants;  // base first, then in the plan's order
  int queries = 0;                    // the first `queries` random-query starts of the scenario
  std::vector<ComponentConfig> samplers;  // in the plan's order, sweeps expanded
  /// The task's own trials per query; unset: the plan's.
  std::optional<int> trials;
  const PlanVariant& base() const { return variants.front(); }
};

struct ExperimentPlan {
  std::vector<ComponentConfig> planners = {{"rrt", "rrt", Json::object()}};  // run on every task, sweeps expanded
  std::string name;
  std::string file;
  std::uint64_t content_hash = 0;
  std::uint64_t base_seed = 1;
  int trials = 10;
  DrawMethod draw = DrawMethod::kAlias;  // the default of the samplers' `draw` (already in their params)
  std::vector<PlanTask> tasks;
  int trials_of(const PlanTask& t) const { return t.trials.value_or(trials); }
};

/// Throws std::runtime_error listing every problem ("FILE: /pointer: what"): unknown keys,
/// unknown planners or samplers or parameters of theirs, invalid parameter values (a planner's
/// checked with every variant's /planner/NAME), names that are not safe, repeat, or are another
/// registry entry's, a planner whose parameters a task's scenario lacks, scenarios
/// or variants that do not load, an override of a field whose parent is not there, variant
/// names that are not safe names or repeat, trials or queries <= 0, repeated tasks.
ExperimentPlan load_experiment_plan(const std::string& path);
/// The same for the plan's text; `path` names it in messages and is where its scenario paths are
/// resolved from (the file need not exist).
ExperimentPlan load_experiment_plan_text(const std::string& text, const std::string& path);

}  // namespace rrtbench::cli
