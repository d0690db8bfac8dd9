#include "core/planning/rrt.h"

#include "core/planning/select_input.h"
#include "core/samplers/sampler.h"

namespace rrtbench {

Rrt::Rrt(const Problem& problem)
    : Planner(problem),
      nearest_(*problem.metric, vertex_capacity(problem)),
      candidates_(problem.model->input_count()) {}

int Rrt::select_input(const State& x_near, const State& x_rand, State* x_new,
                      std::int64_t* checks) {
  return rrtbench::select_input(problem(), x_near, x_rand, candidates_, x_new, checks);
}

PlanOutcome Rrt::do_plan(const State& start, Sampler& sampler, Rng& rng) {
  const Problem& p = problem();
  const Metric& metric = *p.metric;
  Tree& tree = mutable_tree();
  nearest_.clear();
  tree.add(start, -1, -1, start);
  nearest_.insert(start);

  PlanOutcome r;
  int goal_vertex = 0;
  double goal_distance = metric(start, p.goal);
  int iterations = 0;
  while (iterations < p.max_iterations &&
         !within_tolerance(*p.space, tree.state[goal_vertex], p.goal, p.goal_tolerance)) {
    if (out_of_time(iterations)) {
      r.timed_out = true;
      break;
    }
    ++iterations;
    const State x_rand = sampler.sample(rng);
    const int near = nearest_.nearest(x_rand);
    State x_new;
    const int input = select_input(tree.state[near], x_rand, &x_new, &r.collision_checks);
    if (input < 0) continue;
    const int v = tree.add(x_new, near, input, x_rand);
    nearest_.insert(x_new);
    const double d = metric(x_new, p.goal);
    if (d < goal_distance) {
      goal_distance = d;
      goal_vertex = v;
    }
  }

  r.success = within_tolerance(*p.space, tree.state[goal_vertex], p.goal, p.goal_tolerance);
  r.iterations = iterations;
  r.goal_vertex = goal_vertex;
  r.goal_distance = goal_distance;
  if (r.success) {
    r.path = tree.path_to(goal_vertex);
    r.first_path = r.path;
    r.first_solution_iteration = iterations;
  }
  return r;
}

}  // namespace rrtbench
