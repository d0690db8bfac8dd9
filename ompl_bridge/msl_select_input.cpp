#include "ompl_bridge/msl_select_input.h"

#include <ompl/control/spaces/DiscreteControlSpace.h>

#include "ompl_bridge/state_space.h"

namespace rrtbench::omplbridge {

MslSelectInput::MslSelectInput(const oc::SpaceInformation* si, int input_count,
                               LoopCounters* counters, TreeLog* log)
    : DirectedControlSampler(si),
      input_count_(input_count),
      counters_(counters),
      log_(log),
      candidate_(si->allocState()),
      best_(si->allocState()) {}

MslSelectInput::~MslSelectInput() {
  si_->freeState(candidate_);
  si_->freeState(best_);
}

unsigned int MslSelectInput::sampleTo(oc::Control* control, const oc::Control* /*previous*/,
                                      const ob::State* source, ob::State* dest) {
  return sampleTo(control, source, dest);
}

unsigned int MslSelectInput::sampleTo(oc::Control* control, const ob::State* source,
                                      ob::State* dest) {
  ++counters_->iterations;
  int& input = control->as<oc::DiscreteControlSpace::ControlType>()->value;
  double d_min = si_->distance(source, dest);
  int best = -1;
  for (int i = 0; i < input_count_; ++i) {
    input = i;
    si_->propagate(source, control, 1, candidate_);
    const double d = si_->distance(candidate_, dest);
    if (d < d_min && !si_->equalStates(candidate_, source)) {
      ++counters_->collision_checks;
      if (si_->isValid(candidate_)) {
        d_min = d;
        best = i;
        si_->copyState(best_, candidate_);
      }
    }
  }
  if (best < 0) return 0;
  ++counters_->extensions;
  if (log_) {
    const int dim = static_cast<int>(si_->getStateDimension());
    log_->extensions.push_back({source, best, to_state(dest, dim)});
  }
  input = best;
  si_->copyState(dest, best_);  // control::RRT adds dest, the sample's buffer, as the new vertex
  return 1;
}

}  // namespace rrtbench::omplbridge
