#include "core/rrt.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rrtbench {

bool within_tolerance(const StateSpace& space, const State& a, const State& b,
                      const State& tolerance) {
  for (int i = 0; i < space.dim; ++i) {
    const double d = space.is_angle[i] ? angle_distance(a[i], b[i]) : std::fabs(a[i] - b[i]);
    if (!(d <= tolerance[i])) return false;
  }
  return true;
}

namespace {
int vertex_capacity(const Problem& p) {
  if (p.max_iterations < 0 || p.max_iterations == std::numeric_limits<int>::max())
    throw std::invalid_argument("max_iterations must be in [0, INT_MAX)");
  return p.max_iterations + 1;  // the root plus at most one vertex per iteration
}
}  // namespace

Rrt::Rrt(const Problem& problem)
    : problem_(problem),
      nearest_(*problem.metric, vertex_capacity(problem)),
      candidates_(static_cast<std::size_t>(problem.model->input_count())) {
  tree_.reserve(vertex_capacity(problem));
}

int Rrt::select_input(const State& x_near, const State& x_rand, State* x_new,
                      std::int64_t* checks) {
  const Metric& metric = *problem_.metric;
  problem_.model->propagate_all(x_near, candidates_);
  double d_min = metric(x_near, x_rand);
  int best = -1;
  const int n = problem_.model->input_count();
  for (int i = 0; i < n; ++i) {
    const State& x = candidates_[i];
    const double d = metric(x, x_rand);
    // MSL tests validity before x != x_near; the order cannot change the outcome or the
    // number of checks, since x == x_near gives d == d_min, which never passes d < d_min.
    if (d < d_min && x != x_near) {
      ++*checks;
      if (state_valid(problem_, x)) {
        d_min = d;
        best = i;
      }
    }
  }
  if (best >= 0) *x_new = candidates_[best];
  return best;
}

PlanResult Rrt::plan(Sampler& sampler, Rng& rng) {
  const auto t0 = std::chrono::steady_clock::now();
  const Problem& p = problem_;
  const Metric& metric = *p.metric;
  tree_.clear();
  nearest_.clear();
  tree_.add(p.start, -1, -1, p.start);
  nearest_.insert(p.start);

  PlanResult r;
  int goal_vertex = 0;
  double goal_distance = metric(p.start, p.goal);
  int iterations = 0;
  while (iterations < p.max_iterations &&
         !within_tolerance(*p.space, tree_.state[goal_vertex], p.goal, p.goal_tolerance)) {
    ++iterations;
    const State x_rand = sampler.sample(rng);
    const int near = nearest_.nearest(x_rand);
    State x_new;
    const int input = select_input(tree_.state[near], x_rand, &x_new, &r.collision_checks);
    if (input < 0) continue;
    const int v = tree_.add(x_new, near, input, x_rand);
    nearest_.insert(x_new);
    const double d = metric(x_new, p.goal);
    if (d < goal_distance) {
      goal_distance = d;
      goal_vertex = v;
    }
  }

  r.success = within_tolerance(*p.space, tree_.state[goal_vertex], p.goal, p.goal_tolerance);
  r.iterations = iterations;
  r.tree_vertices = tree_.size();
  r.added_vertices = tree_.size() - 1;
  r.connectivity = iterations > 0 ? static_cast<double>(r.added_vertices) / iterations : 0.0;
  r.goal_vertex = goal_vertex;
  r.goal_distance = goal_distance;
  if (r.success) {
    r.path = tree_.path_to(goal_vertex);
    r.path_vertices = static_cast<int>(r.path.size());
    for (std::size_t i = 1; i < r.path.size(); ++i) {
      const State& a = tree_.state[r.path[i - 1]];
      const State& b = tree_.state[r.path[i]];
      r.path_length_m += std::hypot(b[0] - a[0], b[1] - a[1]);
    }
  }
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace rrtbench
