#pragma once
// The kinodynamic RRT with MSL's semantics (rrt.C, planner.C):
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

#include "core/metric.h"
#include "core/models/model.h"
#include "core/nearest_kdtree.h"
#include "core/random.h"
#include "core/samplers/sampler.h"
#include "core/tree.h"
#include "core/world.h"

namespace rrtbench {

/// Everything a run plans against; all referenced objects outlive the planner.
struct Problem {
  const Model* model = nullptr;
  const World* world = nullptr;
  const StateSpace* space = nullptr;
  const Metric* metric = nullptr;
  State start{};
  State goal{};
  State goal_tolerance{};  // per coordinate, > 0; angles compared wrapped
  int max_iterations = 10000;
};

struct PlanResult {
  bool success = false;
  int iterations = 0;
  int tree_vertices = 0;   // root included
  int added_vertices = 0;
  double connectivity = 0.0;  // added_vertices / iterations (0 when no iteration ran)
  int goal_vertex = 0;        // the vertex nearest the goal (the path's end on success)
  double goal_distance = 0.0; // metric(goal_vertex, goal)
  std::vector<int> path;      // root .. goal_vertex on success, empty otherwise
  int path_vertices = 0;      // path.size(), root included
  double path_length_m = 0.0; // sum of Euclidean (x, y) steps along the path
  std::int64_t collision_checks = 0;  // validity tests of candidate end states
  double time_s = 0.0;
};

/// Per-coordinate tolerance test, MSL's GapSatisfied.
bool within_tolerance(const StateSpace& space, const State& a, const State& b,
                      const State& tolerance);

/// True when s satisfies the state bounds and its footprint is free.
inline bool state_valid(const Problem& p, const State& s) {
  return p.space->contains(s) && p.world->footprint_free(s[0], s[1], s[2]);
}

/// A planner with buffers sized once, reused across runs of the same problem.
class Rrt {
 public:
  /// Precondition: 0 <= problem.max_iterations < INT_MAX.
  explicit Rrt(const Problem& problem);
  /// Grows a new tree from problem.start. Deterministic in (problem, sampler, rng state).
  PlanResult plan(Sampler& sampler, Rng& rng);
  const Tree& tree() const { return tree_; }
  /// Plans the next runs from another start (a random query); the goal stays.
  void set_start(const State& start) { problem_.start = start; }

  /// MSL's SelectInput from x_near towards x_rand: the chosen input, or -1 when no candidate
  /// improves; *x_new receives the end state. Counts validity tests in *checks.
  int select_input(const State& x_near, const State& x_rand, State* x_new,
                   std::int64_t* checks);

 private:
  Problem problem_;
  Tree tree_;
  NearestKdTree nearest_;
  std::vector<State> candidates_;
};

}  // namespace rrtbench
