#include "core/planning/planner_registry.h"

#include <optional>
#include <stdexcept>

#include "core/planning/rrt.h"
#include "core/planning/sst.h"

namespace rrtbench {


const std::map<std::string, PlannerSpec>& builtin_planners() {
  static const std::map<std::string, PlannerSpec> planners = [] {
    std::map<std::string, PlannerSpec> p;
    p["rrt"] = PlannerSpec{
        .name = "rrt",
        .description = "the kinodynamic RRT with MSL's semantics (rrt.C): exact nearest vertex, "
                       "SelectInput over every input, stops at the first solution",
        .success_rule = kMslNearestVertexRule,
        .section = "",
        .implementation = "",
        .sampling = "",
        .needs_section = false,
        .check_section = {},
        .build = [](const Problem& problem, const Json*) -> std::unique_ptr<Planner> {
          return std::make_unique<Rrt>(problem);
        }};
    p["sst"] = PlannerSpec{
        .name = "sst",
        .description = "SST (Li, Littlefield, Bekris 2016) as OMPL's control::SST: best-near "
                       "selection within selection_radius, witnesses pruning_radius apart, "
                       "extension by SelectInput or one random input; anytime, runs the whole "
                       "budget (docs/SST.md)",
        .success_rule = kAnyVertexRule,
        .section = "",
        .implementation = "",
        .sampling = "",
        .needs_section = true,
        .check_section = [](const JsonContext& ctx, const Json& section,
                            const std::string& pointer, const StateSpace&) {
          read_sst_params(ctx, section, pointer);
        },
        .build = [](const Problem& problem, const Json* section) -> std::unique_ptr<Planner> {
          if (!section) throw std::invalid_argument("planner sst needs the section /planner/sst");
          Diagnostics problems;
          const std::optional<SstParams> params =
              read_sst_params(JsonContext("planner sst", problems), *section, "/planner/sst");
          if (!params) throw std::invalid_argument(problems.front().str());
          return std::make_unique<Sst>(problem, *params);
        }};
    return p;
  }();
  return planners;
}

const PlannerSpec& planner_spec(const std::string& name) { return planner_spec_in(builtin_planners(), name); }

const PlannerSpec& planner_spec_in(const std::map<std::string, PlannerSpec>& planners, const std::string& name) {
  const auto it = planners.find(name);
  if (it != planners.end()) return it->second;
  std::string known;
  for (const auto& [n, spec] : planners) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown planner \"" + name + "\" (known: " + known + ")");
}

}  // namespace rrtbench
