#pragma once
// Every planner a run can name: rrtbench's own (core/planning/planner_registry.h) and, when the
// build has them, peer libraries' (OMPL's ompl-rrt, ompl-rrt-same-draws, ompl-sst), which the
// runner registers beside them (peer_planners.h). One immutable table, built on first use.
#include <map>
#include <string>
#include <vector>

#include "core/planning/planner_registry.h"
#include "core/samplers/sampler_registry.h"

namespace rrtbench::cli {

const std::map<std::string, PlannerSpec>& registered_planners();

/// The spec of `name`; throws std::invalid_argument naming the known planners otherwise.
const PlannerSpec& registered_planner(const std::string& name);

/// Whether runs of `planner` can be keyed by `sampler`: a planner that draws x_rand with its own
/// generators (PlannerSpec::sampling "ompl") draws what U-PDF draws, so it runs with "uniform"
/// only (a plan leaves out its other pairs; a command refuses them); every other pair runs.
bool planner_runs_sampler(const PlannerSpec& planner, const SamplerSpec& sampler);

}  // namespace rrtbench::cli
