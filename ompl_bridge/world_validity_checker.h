#pragma once
// OMPL's validity check through rrtbench's: the state bounds and the footprint in the world.
#include <ompl/base/StateValidityChecker.h>

#include "core/planning/problem.h"
#include "ompl_bridge/state_space.h"

namespace rrtbench::omplbridge {

class WorldValidityChecker final : public ob::StateValidityChecker {
 public:
  /// `problem`'s world and space must outlive this object.
  WorldValidityChecker(ob::SpaceInformation* si, const Problem& problem)
      : StateValidityChecker(si), problem_(problem) {}
  bool isValid(const ob::State* s) const override {
    return state_valid(problem_, to_state(s, problem_.space->dim));
  }

 private:
  const Problem& problem_;
};

}  // namespace rrtbench::omplbridge
