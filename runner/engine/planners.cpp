#include "runner/engine/planners.h"

#include <stdexcept>

#include "runner/engine/peer_planners.h"

namespace rrtbench::cli {

const std::map<std::string, PlannerSpec>& registered_planners() {
  static const std::map<std::string, PlannerSpec> planners = [] {
    std::map<std::string, PlannerSpec> all = builtin_planners();
    for (PlannerSpec& p : peer_planners()) {
      const std::string name = p.name;
      if (!all.emplace(name, std::move(p)).second)
        throw std::logic_error("peer planner " + name + " has the name of a planner registered before it");
    }
    return all;
  }();
  return planners;
}

const PlannerSpec& registered_planner(const std::string& name) { return planner_spec_in(registered_planners(), name); }

bool planner_runs_sampler(const PlannerSpec& planner, const SamplerSpec& sampler) {
  return planner.sampling != "ompl" || sampler.name == "uniform";
}

}  // namespace rrtbench::cli
