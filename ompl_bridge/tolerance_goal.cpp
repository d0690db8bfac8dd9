#include "ompl_bridge/tolerance_goal.h"

#include <stdexcept>

#include "ompl_bridge/state_space.h"

namespace rrtbench::omplbridge {

std::string success_rule_name(SuccessRule rule) {
  return rule == SuccessRule::kMslNearestVertex ? "msl_nearest_vertex" : "any_vertex_within_tolerance";
}

SuccessRule parse_success_rule(const std::string& name) {
  for (SuccessRule r : {SuccessRule::kMslNearestVertex, SuccessRule::kAnyVertexWithinTolerance})
    if (name == success_rule_name(r)) return r;
  throw std::invalid_argument("\"" + name +
                              "\" is not msl_nearest_vertex or any_vertex_within_tolerance");
}

ToleranceGoal::ToleranceGoal(const ob::SpaceInformationPtr& si, const Problem& problem,
                             SuccessRule rule, TreeLog* log)
    : GoalSampleableRegion(si), problem_(problem), rule_(rule), log_(log) {}

void ToleranceGoal::reset(const State& root) {
  vertices_seen_ = 0;
  goal_vertex_ = 0;
  goal_distance_ = (*problem_.metric)(root, problem_.goal);
  solved_ = within_tolerance(*problem_.space, root, problem_.goal, problem_.goal_tolerance);
}

bool ToleranceGoal::isSatisfied(const ob::State* st) const {
  return within_tolerance(*problem_.space, to_state(st, problem_.space->dim), problem_.goal,
                          problem_.goal_tolerance);
}

bool ToleranceGoal::isSatisfied(const ob::State* st, double* distance) const {
  const State x = to_state(st, problem_.space->dim);
  const int vertex = ++vertices_seen_;
  if (log_) log_->vertices.push_back(st);
  const double d = (*problem_.metric)(x, problem_.goal);
  if (distance) *distance = d;
  const bool inside = within_tolerance(*problem_.space, x, problem_.goal, problem_.goal_tolerance);
  const bool nearest = d < goal_distance_;
  if (nearest || (inside && rule_ == SuccessRule::kAnyVertexWithinTolerance)) {
    goal_vertex_ = vertex;
    goal_distance_ = d;
  }
  solved_ = inside && (nearest || rule_ == SuccessRule::kAnyVertexWithinTolerance);
  return solved_;
}

double ToleranceGoal::distanceGoal(const ob::State* st) const {
  return (*problem_.metric)(to_state(st, problem_.space->dim), problem_.goal);
}

void ToleranceGoal::sampleGoal(ob::State* st) const {
  from_state(problem_.goal, st, problem_.space->dim);
}

}  // namespace rrtbench::omplbridge
