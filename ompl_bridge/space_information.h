#pragma once
// The control::SpaceInformation for a problem: the scenario's state space and metric, a discrete
// control space of the model's inputs, the model as state propagator for one planner step, and
// the world as validity checker. Set up and ready to propagate and check.
#include <memory>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/control/SpaceInformation.h>

#include "core/planning/problem.h"

namespace rrtbench::omplbridge {

/// All objects `problem` refers to must outlive the result; `problem` itself too (the validity
/// checker reads its world and space through it).
std::shared_ptr<ompl::control::SpaceInformation> make_space_information(const Problem& problem,
                                                                        double step_s);

/// Makes `start` the problem definition's only start state and forgets its solutions.
void set_only_start(ompl::base::ProblemDefinition& pdef, const std::shared_ptr<ompl::control::SpaceInformation>& si,
                    const State& start, int dim);

}  // namespace rrtbench::omplbridge
