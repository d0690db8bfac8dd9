#pragma once
// What every planner plans against, and the two tests all of them share: validity of a state
// and MSL's per-coordinate goal tolerance. No planner, loader or Box2D header is needed here
// (world.h keeps Box2D behind world.cpp).
#include <limits>

#include "core/metric.h"
#include "core/models/model.h"
#include "core/state.h"
#include "core/world.h"

namespace rrtbench {

/// Everything a run plans against; all referenced objects outlive the planner.
/// Invariants: every pointer set; goal_tolerance > 0 per coordinate; 0 <= max_iterations < INT_MAX;
/// time_limit_s > 0.
struct Problem {
  const Model* model = nullptr;
  const World* world = nullptr;
  const StateSpace* space = nullptr;
  const Metric* metric = nullptr;
  State start{};
  State goal{};
  State goal_tolerance{};  // per coordinate, > 0; angles compared wrapped
  int max_iterations = 10000;  // the budget counts iterations, failed extensions included
  /// The wall-clock budget of a run, s, from the start of plan(); infinite for none. A run that
  /// stops on it depends on the machine (PlanOutcome::timed_out says when one did).
  double time_limit_s = std::numeric_limits<double>::infinity();
  /// The planner step the model integrates, s (its StepParams::step_s): what a peer library's
  /// propagator (OMPL's) is told a control lasts.
  double step_s = 1.0;
};

/// Per-coordinate tolerance test, MSL's GapSatisfied.
bool within_tolerance(const StateSpace& space, const State& a, const State& b,
                      const State& tolerance);

/// True when s satisfies the state bounds and its footprint is free. Inline: the planners call it
/// for every candidate that beats the best.
inline bool state_valid(const Problem& p, const State& s) {
  return p.space->contains(s) && p.world->footprint_free(s[0], s[1], s[2]);
}

/// state_valid, given the cos and sin of s's heading within 1e-12: the same answer.
inline bool state_valid(const Problem& p, const State& s, HeadingRotation rotation) {
  return p.space->contains(s) && p.world->footprint_free(s[0], s[1], s[2], rotation);
}

}  // namespace rrtbench
