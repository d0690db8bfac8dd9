#pragma once
// The scenario's goal for OMPL: the goal state with its per-coordinate tolerance, sampleable for
// OMPL's own goal biasing. control::RRT asks the goal once about every vertex it adds, in order,
// and stops at the first "satisfied"; the rule decides what that means:
//  - msl_nearest_vertex (rrtbench's, MSL's): satisfied when the new vertex is strictly nearer the
//    goal under the metric than every earlier vertex (so it becomes the vertex MSL tests) and
//    within tolerance. This depends on the vertices seen so far: reset() before every solve.
//  - any_vertex_within_tolerance (OMPL's usual GoalRegion test): the new vertex within tolerance.
#include <cstdint>
#include <string>

#include <ompl/base/goals/GoalSampleableRegion.h>

#include "core/planning/problem.h"
#include "ompl_bridge/tree_log.h"

namespace rrtbench::omplbridge {

namespace ob = ompl::base;

enum class SuccessRule { kMslNearestVertex, kAnyVertexWithinTolerance };

/// The name a record carries (core/planning/planner.h: kMslNearestVertexRule, kAnyVertexRule).
std::string success_rule_name(SuccessRule rule);
/// Throws std::invalid_argument for an unknown name.
SuccessRule parse_success_rule(const std::string& name);

class ToleranceGoal final : public ob::GoalSampleableRegion {
 public:
  /// `problem`'s space and metric must outlive this object; `log` may be null.
  ToleranceGoal(const ob::SpaceInformationPtr& si, const Problem& problem, SuccessRule rule,
                TreeLog* log);

  /// Forgets the vertices seen; the next vertex seen is number 1 (the root is 0).
  void reset(const State& root);
  bool solved() const { return solved_; }
  /// The vertex the run reports: the satisfying one, or else the one nearest the goal.
  int goal_vertex() const { return goal_vertex_; }
  double goal_distance() const { return goal_distance_; }

  bool isSatisfied(const ob::State* st) const override;
  bool isSatisfied(const ob::State* st, double* distance) const override;
  double distanceGoal(const ob::State* st) const override;
  void sampleGoal(ob::State* st) const override;
  unsigned int maxSampleCount() const override { return 1; }

 private:
  const Problem& problem_;
  SuccessRule rule_;
  TreeLog* log_;
  mutable int vertices_seen_ = 0;
  mutable int goal_vertex_ = 0;
  mutable double goal_distance_ = 0.0;
  mutable bool solved_ = false;
};

}  // namespace rrtbench::omplbridge
