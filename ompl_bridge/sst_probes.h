#pragma once
// What OMPL's control::SST (1.5.2) does not report but a run needs, observed at the three
// interfaces its loop calls (src/ompl/control/planners/sst/src/SST.cpp, solve()). With goal bias
// 0 and min = max control duration 1, every iteration is:
//   sampler_->sampleUniform(rstate)                    -> CountingUniformSampler: one per iteration
//   selectNode, controlSampler_->sample(rctrl)
//   siC_->propagateWhileValid(x_sel, rctrl, 1, rstate) -> LoggingPropagator (one step), then
//                                                         CountingValidityChecker (one test)
//   witness test; when x_new is added: nn_->add, goal->isSatisfied(x_new, &d) (ToleranceGoal,
//   which appends x_new's state to the TreeLog)
// So SST adds at most one vertex per iteration, after that iteration's propagation: the
// extension of the k-th added vertex is the last propagation made before the goal heard of it.
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/control/spaces/DiscreteControlSpace.h>

#include "core/state.h"
#include "ompl_bridge/state_space.h"
#include "ompl_bridge/tree_log.h"

namespace rrtbench::omplbridge {

namespace oc = ompl::control;

/// One run of SST as the probes saw it; clear() before every solve.
struct SstLoop {
  std::int64_t iterations = 0;        // x_rand draws = SST iterations (goal bias 0)
  std::int64_t collision_checks = 0;  // validity tests made after the first draw
  State sample{};                     // the last x_rand (SST overwrites its buffer with x_new)
  TreeLog log;                        // vertices from the goal, extensions from the propagator
  std::vector<int> extension_iteration;  // parallel to log.extensions: the iteration of each

  void clear() {
    iterations = 0;
    collision_checks = 0;
    log.clear();
    extension_iteration.clear();
  }
  /// Drops the trailing extension that added no vertex: afterwards log.extensions[k] (and
  /// extension_iteration[k]) belong to log.vertices[k].
  void trim() {
    log.extensions.resize(log.vertices.size());
    extension_iteration.resize(log.vertices.size());
  }
};

/// OMPL's uniform state sampler on an RNG seeded per run, counting and keeping its draws.
class CountingUniformSampler final : public ompl::base::RealVectorStateSampler {
 public:
  /// `loop` must outlive this object.
  CountingUniformSampler(const ompl::base::StateSpace* space, std::uint32_t seed, SstLoop* loop)
      : RealVectorStateSampler(space), loop_(loop), dim_(static_cast<int>(space->getDimension())) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ompl::base::State* state) override {
    RealVectorStateSampler::sampleUniform(state);
    ++loop_->iterations;
    loop_->sample = to_state(state, dim_);
  }

 private:
  SstLoop* loop_;
  int dim_;
};

/// OMPL's discrete control sampler (a uniform input index) on an RNG seeded per run.
class SeededDiscreteControlSampler final : public oc::DiscreteControlSampler {
 public:
  SeededDiscreteControlSampler(const oc::ControlSpace* space, std::uint32_t seed)
      : DiscreteControlSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

/// The problem's propagator, logging every propagation as the pending extension (the source
/// vertex, the input, the iteration's x_rand): pushed when the previous one added a vertex,
/// overwritten when it did not.
class LoggingPropagator final : public oc::StatePropagator {
 public:
  /// `loop` must outlive this object.
  LoggingPropagator(oc::SpaceInformation* si, oc::StatePropagatorPtr inner, SstLoop* loop)
      : StatePropagator(si), inner_(std::move(inner)), loop_(loop) {}

  void propagate(const ompl::base::State* state, const oc::Control* control, double duration,
                 ompl::base::State* result) const override {
    inner_->propagate(state, control, duration, result);
    const TreeLog::Extension e{state, control->as<oc::DiscreteControlSpace::ControlType>()->value,
                               loop_->sample};
    const int iteration = static_cast<int>(loop_->iterations);
    TreeLog& log = loop_->log;
    if (log.extensions.size() > log.vertices.size()) {
      log.extensions.back() = e;
      loop_->extension_iteration.back() = iteration;
    } else {
      log.extensions.push_back(e);
      loop_->extension_iteration.push_back(iteration);
    }
  }
  bool canPropagateBackward() const override { return inner_->canPropagateBackward(); }

 private:
  oc::StatePropagatorPtr inner_;
  SstLoop* loop_;
};

/// The problem's validity checker, counting the tests made once the loop has begun (SST also
/// tests the start, through PlannerInputStates, before its first draw; that one is not a
/// candidate and rrtbench's planners do not count it either).
class CountingValidityChecker final : public ompl::base::StateValidityChecker {
 public:
  /// `loop` must outlive this object.
  CountingValidityChecker(ompl::base::SpaceInformation* si, ompl::base::StateValidityCheckerPtr inner,
                          SstLoop* loop)
      : StateValidityChecker(si), inner_(std::move(inner)), loop_(loop) {}
  bool isValid(const ompl::base::State* s) const override {
    if (loop_->iterations > 0) ++loop_->collision_checks;
    return inner_->isValid(s);
  }

 private:
  ompl::base::StateValidityCheckerPtr inner_;
  SstLoop* loop_;
};

}  // namespace rrtbench::omplbridge
