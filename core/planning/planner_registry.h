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
  /// The goal test its records use (kMslNearestVertexRule, kAnyVertexRule).
  std::string success_rule;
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
};

/// The built-in planners ("rrt", "sst"), an immutable table.
const std::map<std::string, PlannerSpec>& builtin_planners();

/// The spec of `name`; throws std::invalid_argument naming the known planners otherwise.
const PlannerSpec& planner_spec(const std::string& name);

}  // namespace rrtbench
