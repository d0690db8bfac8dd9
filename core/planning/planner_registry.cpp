#include "core/planning/planner_registry.h"

#include <stdexcept>

#include "core/planning/rrt.h"

namespace rrtbench {

const std::map<std::string, PlannerSpec>& builtin_planners() {
  static const std::map<std::string, PlannerSpec> planners = [] {
    std::map<std::string, PlannerSpec> p;
    p["rrt"] = PlannerSpec{
        .name = "rrt",
        .description = "the kinodynamic RRT with MSL's semantics (rrt.C): exact nearest vertex, "
                       "SelectInput over every input, stops at the first solution",
        .success_rule = kMslNearestVertexRule,
        .needs_section = false,
        .check_section = {},
        .build = [](const Problem& problem, const Json*) -> std::unique_ptr<Planner> {
          return std::make_unique<Rrt>(problem);
        }};
    return p;
  }();
  return planners;
}

const PlannerSpec& planner_spec(const std::string& name) {
  const auto& planners = builtin_planners();
  const auto it = planners.find(name);
  if (it != planners.end()) return it->second;
  std::string known;
  for (const auto& [n, spec] : planners) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown planner \"" + name + "\" (known: " + known + ")");
}

}  // namespace rrtbench
