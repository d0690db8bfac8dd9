#include "core/planning/planner.h"

#include "core/samplers/sampler.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rrtbench {

int vertex_capacity(const Problem& p) {
  if (p.max_iterations < 0 || p.max_iterations == std::numeric_limits<int>::max())
    throw std::invalid_argument("max_iterations must be in [0, INT_MAX)");
  return p.max_iterations + 1;  // the root plus at most one vertex per iteration
}

Planner::Planner(const Problem& problem) : problem_(problem) {
  if (!problem.model || !problem.world || !problem.space || !problem.metric)
    throw std::invalid_argument("the problem lacks a model, world, state space or metric");
  for (int i = 0; i < problem.space->dim; ++i)
    if (!(problem.goal_tolerance[i] > 0.0))
      throw std::invalid_argument("the goal tolerance of " + problem.space->names[i] +
                                  " must be > 0");
  if (!(problem.time_limit_s > 0.0)) throw std::invalid_argument("the time limit must be > 0 s");
  tree_.reserve(vertex_capacity(problem));
}

PlanOutcome Planner::plan(const State& start, Sampler& sampler, Rng& rng) {
  for (int i = 0; i < problem_.space->dim; ++i)
    if (!std::isfinite(start[i]))
      throw std::invalid_argument("the start's " + problem_.space->names[i] + " is not finite");
  if (!state_valid(problem_, start))
    throw std::invalid_argument("the start is outside the state bounds or in collision");
  const auto t0 = std::chrono::steady_clock::now();
  deadline_ = Deadline(t0, problem_.time_limit_s);
  tree_.clear();
  sampler.begin_run();
  PlanOutcome outcome = do_plan(start, sampler, rng);
  if (!(outcome.time_s > 0.0))
    outcome.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return outcome;
}

}  // namespace rrtbench
