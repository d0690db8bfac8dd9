#include "ompl_bridge/ompl_planner.h"

#include <chrono>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/config.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/planners/rrt/RRT.h>

#include "core/planning/deadline.h"
#include "ompl_bridge/space_information.h"
#include "ompl_bridge/state_samplers.h"
#include "ompl_bridge/state_space.h"

namespace rrtbench::omplbridge {

// Debian's config.h leaves OMPL_VERSION empty; the numeric parts are set.
std::string ompl_version() {
  return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
         std::to_string(OMPL_PATCH_VERSION);
}

std::string planner_name() { return "ompl::control::RRT (OMPL " + ompl_version() + ")"; }

/// control::RRT with its goal-biasing RNG seeded per run.
class SeededRrt final : public oc::RRT {
 public:
  using RRT::RRT;
  void seed(std::uint32_t s) { rng_.setLocalSeed(s); }
};

OmplPlanner::OmplPlanner(const Problem& problem, const OmplOptions& options)
    : problem_(problem), options_(options) {
  const int inputs = problem.model->input_count();
  si_ = make_space_information(problem_, options.step_s);
  si_->getStateSpace()->setStateSamplerAllocator([this](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    if (sampler_) return std::make_shared<RrtbenchStateSampler>(s, *sampler_, *rng_);
    return std::make_shared<SeededUniformSampler>(s, uniform_seed_);
  });
  TreeLog* log = &log_;
  si_->setDirectedControlSamplerAllocator([this, inputs, log](const oc::SpaceInformation* si) {
    return std::make_shared<MslSelectInput>(si, inputs, &counters_, log);
  });
  log_.reserve(problem.max_iterations);

  pdef_ = std::make_shared<ob::ProblemDefinition>(si_);
  goal_ = std::make_shared<ToleranceGoal>(si_, problem_, options.rule, log);
  pdef_->setGoal(goal_);
  planner_ = std::make_shared<SeededRrt>(si_);
  planner_->setProblemDefinition(pdef_);
  planner_->setup();
}

OmplPlanner::~OmplPlanner() = default;

PlanOutcome OmplPlanner::plan(std::uint64_t seed, double goal_bias) { return plan(Rng(seed).state(), goal_bias); }

PlanOutcome OmplPlanner::plan(const std::array<std::uint64_t, 4>& seed_words, double goal_bias) {
  const auto planner_seed = static_cast<std::uint32_t>(seed_words[0]);
  uniform_seed_ = static_cast<std::uint32_t>(seed_words[1]);
  sampler_ = nullptr;
  rng_ = nullptr;
  planner_->setGoalBias(goal_bias);
  planner_->clear();  // drops the last tree and the samplers, which solve() allocates anew
  planner_->seed(planner_seed);
  return solve();
}

PlanOutcome OmplPlanner::plan(Sampler& sampler, Rng& rng) {
  sampler_ = &sampler;
  rng_ = &rng;
  sampler.begin_run();
  planner_->setGoalBias(0.0);  // an rrtbench sampler does its own goal biasing
  planner_->clear();
  PlanOutcome r = solve();
  sampler_ = nullptr;
  rng_ = nullptr;
  return r;
}

const Tree& OmplPlanner::tree() const {
  if (!tree_built_) {
    const int dim = problem_.space->dim;
    tree_ = log_.tree(problem_.start, [dim](const ob::State* s) { return to_state(s, dim); });
    tree_built_ = true;
  }
  return tree_;
}

PlanOutcome OmplPlanner::solve() {
  const auto t0 = std::chrono::steady_clock::now();
  const int dim = problem_.space->dim;
  counters_ = {};
  log_.clear();
  set_only_start(*pdef_, si_, problem_.start, dim);
  goal_->reset(problem_.start);
  // MSL tests the start before the first iteration; control::RRT never asks about the root.
  PlanOutcome r;
  if (!goal_->solved()) {
    const int budget = problem_.max_iterations;
    const Deadline deadline(t0, problem_.time_limit_s);
    planner_->solve(ob::PlannerTerminationCondition([this, budget, deadline, &r] {
      if (counters_.iterations >= budget) return true;
      r.timed_out = deadline.passed(counters_.iterations);
      return r.timed_out;
    }));
  }

  r.success = goal_->solved();
  r.iterations = static_cast<int>(counters_.iterations);
  r.goal_vertex = goal_->goal_vertex();
  r.goal_distance = goal_->goal_distance();
  r.collision_checks = counters_.collision_checks;
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  tree_built_ = false;
  if (r.success) {
    r.path = tree().path_to(r.goal_vertex);
    r.first_path = r.path;
    r.first_solution_iteration = r.iterations;
  }
  return r;
}

}  // namespace rrtbench::omplbridge
