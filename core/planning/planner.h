#pragma once
// The planner interface: grow a tree from a start with a sampler and an RNG, and say what came
// out. Non-virtual public entry (Drake's style): plan() checks its inputs and times the run,
// the private do_plan() does the work. What a run *measures* (path metres, density, ...) is
// not computed here but by the run metrics (core/run_metrics/), from (problem, tree, outcome).
#include <cstdint>
#include <vector>

#include "core/planning/deadline.h"
#include "core/planning/problem.h"
#include "core/planning/tree.h"
#include "core/random.h"

namespace rrtbench {

class Sampler;  // core/samplers/sampler.h

/// The names of the goal tests a planner can use, as records write them.
inline constexpr const char* kMslNearestVertexRule = "msl_nearest_vertex";
inline constexpr const char* kAnyVertexRule = "any_vertex_within_tolerance";

/// What one run of a planner produced, beside its tree.
struct PlanOutcome {
  bool success = false;
  int iterations = 0;
  int goal_vertex = 0;         // the vertex nearest the goal under the metric, or the end of
                               // the best solution path on success
  double goal_distance = 0.0;  // metric(goal_vertex, goal)
  std::vector<int> path;       // root .. goal_vertex on success, empty otherwise
  /// The first solution: the iteration that found it (-1 for none) and its path. A planner that
  /// stops at its first solution (RRT) has first_path == path.
  int first_solution_iteration = -1;
  std::vector<int> first_path;
  std::int64_t collision_checks = 0;  // validity tests of candidate states
  bool timed_out = false;             // stopped by the problem's time limit
  double time_s = 0.0;                // wall time of plan(), set by Planner::plan
};

class Planner {
 public:
  virtual ~Planner() = default;
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// Grows a new tree from `start`. Deterministic in (problem, start, sampler, rng state).
  /// Throws std::invalid_argument when start is not finite, outside the state bounds or in
  /// collision. The previous run's tree is replaced.
  PlanOutcome plan(const State& start, Sampler& sampler, Rng& rng);

  const Problem& problem() const { return problem_; }
  /// The last run's tree.
  const Tree& tree() const { return tree_; }

 protected:
  /// Throws std::invalid_argument when the problem breaks its invariants.
  explicit Planner(const Problem& problem);
  Tree& mutable_tree() { return tree_; }
  /// Whether this run's time limit has passed, looked at every few iterations (deadline.h).
  bool out_of_time(long long iteration) const { return deadline_.passed(iteration); }

 private:
  /// The work of plan(): start is valid; the tree is empty; time_s is set by the caller, unless
  /// do_plan sets it to the run's own time (a peer library's planner, whose tree is then copied
  /// into rrtbench's numbering outside its run).
  virtual PlanOutcome do_plan(const State& start, Sampler& sampler, Rng& rng) = 0;

  Problem problem_;
  Tree tree_;
  Deadline deadline_;  // the current run's
};

/// max_iterations + 1: the most vertices a planner adding one vertex per iteration can hold.
/// Throws std::invalid_argument unless 0 <= max_iterations < INT_MAX.
int vertex_capacity(const Problem& p);

}  // namespace rrtbench
