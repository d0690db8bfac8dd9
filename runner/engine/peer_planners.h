#pragma once
// Peer libraries' planners, registered beside rrtbench's own (planners.h). The build compiles one
// definition: ompl_bridge/ompl_planner_specs.cpp when OMPL is found, no_peer_planners.cpp otherwise.
#include <vector>

#include "core/planning/planner_registry.h"

namespace rrtbench::cli {

std::vector<PlannerSpec> peer_planners();

}  // namespace rrtbench::cli
