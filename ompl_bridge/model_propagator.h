#pragma once
// OMPL's state propagator calling rrtbench's model: one planner step of the scenario's
// integrator per call, the control being the index of a discrete input.
#include <stdexcept>
#include <string>

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/control/spaces/DiscreteControlSpace.h>

#include "core/models/model.h"
#include "ompl_bridge/state_space.h"

namespace rrtbench::omplbridge {

namespace oc = ompl::control;

class ModelPropagator final : public oc::StatePropagator {
 public:
  /// `model` must outlive this object; step_s is the scenario's planner step.
  ModelPropagator(oc::SpaceInformation* si, const Model& model, double step_s)
      : StatePropagator(si), model_(model), dim_(model.state_dim()), step_s_(step_s) {}

  void propagate(const ob::State* state, const oc::Control* control, double duration,
                 ob::State* result) const override {
    // The model integrates exactly one planner step; OMPL asks for it with the step size set
    // in the space information, so any other duration is a set-up error.
    if (duration != step_s_)
      throw std::invalid_argument("rrtbench-ompl: the model integrates one step of " +
                                  std::to_string(step_s_) + " s, asked for " +
                                  std::to_string(duration) + " s");
    const int input = control->as<oc::DiscreteControlSpace::ControlType>()->value;
    from_state(model_.propagate(to_state(state, dim_), input), result, dim_);
  }

 private:
  const Model& model_;
  int dim_;
  double step_s_;
};

}  // namespace rrtbench::omplbridge
