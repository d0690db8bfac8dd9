// A build without OMPL: no peer planners.
#include "runner/engine/peer_planners.h"

namespace rrtbench::cli {

std::vector<PlannerSpec> peer_planners() { return {}; }

}  // namespace rrtbench::cli
