#include "ompl_bridge/space_information.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/control/spaces/DiscreteControlSpace.h>

#include "ompl_bridge/model_propagator.h"
#include "ompl_bridge/state_space.h"
#include "ompl_bridge/world_validity_checker.h"

namespace rrtbench::omplbridge {

std::shared_ptr<oc::SpaceInformation> make_space_information(const Problem& problem, double step_s) {
  auto space = std::make_shared<ScenarioStateSpace>(*problem.space, *problem.metric);
  auto controls = std::make_shared<oc::DiscreteControlSpace>(space, 0, problem.model->input_count() - 1);
  auto si = std::make_shared<oc::SpaceInformation>(space, controls);
  si->setStatePropagator(std::make_shared<ModelPropagator>(si.get(), *problem.model, step_s));
  si->setStateValidityChecker(std::make_shared<WorldValidityChecker>(si.get(), problem));
  si->setPropagationStepSize(step_s);
  si->setMinMaxControlDuration(1, 1);
  si->setup();
  return si;
}

void set_only_start(ob::ProblemDefinition& pdef, const std::shared_ptr<oc::SpaceInformation>& si,
                    const State& start, int dim) {
  pdef.clearStartStates();
  pdef.clearSolutionPaths();
  ob::ScopedState<> s(si);
  from_state(start, s.get(), dim);
  pdef.addStartState(s);
}

}  // namespace rrtbench::omplbridge
