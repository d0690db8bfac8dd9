#pragma once
// MSL's SelectInput as an OMPL directed control sampler, so control::RRT does per iteration what
// rrtbench's RRT does: propagate every discrete input one step from x_near through the space
// information, and keep the end state strictly closest to x_rand (starting from
// d_min = metric(x_near, x_rand)) that differs from x_near and is valid; ties keep the earlier
// input. No improving input gives duration 0, which control::RRT does not add.
#include <cstdint>

#include <ompl/control/DirectedControlSampler.h>
#include <ompl/control/SpaceInformation.h>

#include "ompl_bridge/tree_log.h"

namespace rrtbench::omplbridge {

namespace ob = ompl::base;
namespace oc = ompl::control;

/// What the planner loop did, counted where it happens.
struct LoopCounters {
  std::int64_t iterations = 0;        // sampleTo calls: one per control::RRT iteration
  std::int64_t extensions = 0;        // calls that returned an input
  std::int64_t collision_checks = 0;  // validity tests of candidate end states
};

class MslSelectInput final : public oc::DirectedControlSampler {
 public:
  /// `counters` (and `log`, when not null) must outlive this object.
  MslSelectInput(const oc::SpaceInformation* si, int input_count, LoopCounters* counters,
                 TreeLog* log);
  ~MslSelectInput() override;
  MslSelectInput(const MslSelectInput&) = delete;
  MslSelectInput& operator=(const MslSelectInput&) = delete;

  unsigned int sampleTo(oc::Control* control, const ob::State* source, ob::State* dest) override;
  unsigned int sampleTo(oc::Control* control, const oc::Control* previous,
                        const ob::State* source, ob::State* dest) override;

 private:
  int input_count_;
  LoopCounters* counters_;
  TreeLog* log_;
  ob::State* candidate_;
  ob::State* best_;
};

}  // namespace rrtbench::omplbridge
