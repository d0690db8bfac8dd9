#pragma once
// The kinodynamic RRT with MSL's semantics (rrt.C, planner.C), the planner "rrt":
//  - the budget counts iterations, failed extensions included;
//  - x_near is the exact nearest vertex (earliest wins ties);
//  - SelectInput tries every input for one planner step, starting from
//    d_min = metric(x_near, x_rand): a candidate must be strictly closer to x_rand, differ from
//    x_near, and pass the validity check, which runs only for candidates that beat the best so
//    far; ties keep the earlier input;
//  - validity = state bounds (non-angle coordinates) and the footprint at the end state;
//  - success is MSL's GapSatisfied on the vertex nearest the goal under the metric (ties keep
//    the earlier vertex), checked before every iteration; the loop stops at success.
#include <cstdint>
#include <vector>

#include "core/nearest_kdtree.h"
#include "core/planning/planner.h"
#include "core/planning/select_input.h"

namespace rrtbench {

/// Buffers are sized once, reused across runs of the same problem.
class Rrt final : public Planner {
 public:
  explicit Rrt(const Problem& problem);

  /// MSL's SelectInput from x_near towards x_rand (core/planning/select_input.h, with this
  /// planner's scratch): the chosen input, or -1 when no candidate improves; *x_new receives
  /// the end state. Counts validity tests in *checks.
  int select_input(const State& x_near, const State& x_rand, State* x_new,
                   std::int64_t* checks);

 private:
  PlanOutcome do_plan(const State& start, Sampler& sampler, Rng& rng) override;

  NearestKdTree nearest_;
  Candidates candidates_;
};

}  // namespace rrtbench
