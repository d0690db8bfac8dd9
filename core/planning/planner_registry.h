#pragma once
// Planners by name, as samplers and models are (OMPL's allocator pattern): a scenario's planner
// section may hold one object per planner with that planner's own parameters (/planner/NAME),
// which the planner's spec validates when the scenario loads and reads when it builds.
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "core/json_reader.h"
#include "core/planning/planner.h"

namespace rrtbench {

struct PlannerSpec {
  std::string name;
  std::string description;
  /// The goal test its records use (kMslNearestVertexRule, kAnyVertexRule); a planner whose goal
  /// test is a parameter takes it as "success_rule" in its section, which the record then says.
  std::string success_rule;
  /// The /planner/SECTION of a scenario it reads; empty: its own name. (OMPL's SST reads sst's.)
  std::string section;
  /// A peer library's planner: its name and version for records, and where its x_rand come from
  /// ("ompl": the library's own generators, so its runs take no sampler but "uniform";
  /// "rrtbench": the run's sampler). Both empty for rrtbench's own planners.
  std::string implementation;
  std::string sampling;
  /// Whether a scenario must have /planner/NAME for this planner to run on it.
  bool needs_section = false;
  /// Validates /planner/NAME (reporting through ctx at `pointer`); empty for a planner that
  /// takes no parameters, which makes such a section an error.
  std::function<void(const JsonContext& ctx, const Json& section, const std::string& pointer,
                     const StateSpace& space)>
      check_section;
  /// Builds the planner; `section` is the validated /planner/NAME, or null when absent.
  /// Throws std::invalid_argument when it cannot plan the problem.
  std::function<std::unique_ptr<Planner>(const Problem& problem, const Json* section)> build;

  /// The /planner/SECTION name it reads.
  const std::string& section_name() const { return section.empty() ? name : section; }
};

/// The built-in planners ("rrt", "sst"), an immutable table. Peer libraries' planners (OMPL's)
/// are registered beside them in the runner (runner/engine/planners.h).
const std::map<std::string, PlannerSpec>& builtin_planners();

/// The spec of `name`; throws std::invalid_argument naming the known planners otherwise.
const PlannerSpec& planner_spec(const std::string& name);
/// The same in another table of planners (the runner's, OMPL's beside these).
const PlannerSpec& planner_spec_in(const std::map<std::string, PlannerSpec>& planners, const std::string& name);

}  // namespace rrtbench
