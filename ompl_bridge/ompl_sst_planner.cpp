#include "ompl_bridge/ompl_sst_planner.h"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/control/planners/sst/SST.h>

#include "core/planning/deadline.h"
#include "core/random.h"
#include "core/planning/sst.h"
#include "ompl_bridge/ompl_planner.h"
#include "ompl_bridge/space_information.h"
#include "ompl_bridge/state_space.h"

namespace rrtbench::omplbridge {

std::string sst_planner_name() { return "ompl::control::SST (OMPL " + ompl_version() + ")"; }

SstSection read_sst_section(const Json& section, double step_s) {
  // The native planner's reader: one parser of /planner/sst, one set of messages.
  Diagnostics problems;
  const auto params = read_sst_params(JsonContext("the scenario", problems), section, "/planner/sst");
  if (!params) {
    std::string msg;
    for (const Diagnostic& d : problems) msg += (msg.empty() ? "" : "; ") + d.pointer + ": " + d.message;
    throw std::invalid_argument(msg);
  }
  return SstSection{OmplSstOptions{step_s, params->selection_radius, params->pruning_radius},
                    sst_extension_name(params->extension)};
}

/// control::SST with its RNG seeded per run, and read access to what it keeps about the run.
class SeededSst final : public oc::SST {
 public:
  using SST::SST;
  void seed(std::uint32_t s) { rng_.setLocalSeed(s); }
  /// The states of the motions SST holds (its tree as it stands).
  std::vector<const ob::State*> motion_states() const {
    std::vector<Motion*> motions;
    nn_->list(motions);
    std::vector<const ob::State*> states;
    states.reserve(motions.size());
    for (const Motion* m : motions) states.push_back(m->state_);
    return states;
  }
  int witness_count() const { return static_cast<int>(witnesses_->size()); }
  /// The cost of SST's exact solution; infinite when it found none.
  double best_cost() const { return prevSolutionCost_.value(); }
};

OmplSstPlanner::OmplSstPlanner(const Problem& problem, const OmplSstOptions& options)
    : problem_(problem), options_(options) {
  if (!(options.step_s > 0.0) || !std::isfinite(options.step_s))
    throw std::invalid_argument("OMPL SST: step_s must be > 0 and finite");
  if (!(options.selection_radius > 0.0) || !std::isfinite(options.selection_radius) ||
      !(options.pruning_radius > 0.0) || !std::isfinite(options.pruning_radius))
    throw std::invalid_argument("OMPL SST: both radii must be > 0 and finite");
  si_ = make_space_information(problem_, options.step_s);
  // The probes wrap the problem's own propagator and checker (sst_probes.h).
  const oc::StatePropagatorPtr propagator = si_->getStatePropagator();
  const ob::StateValidityCheckerPtr checker = si_->getStateValidityChecker();
  si_->setStatePropagator(std::make_shared<LoggingPropagator>(si_.get(), propagator, &loop_));
  si_->setStateValidityChecker(std::make_shared<CountingValidityChecker>(si_.get(), checker, &loop_));
  si_->setup();
  si_->getStateSpace()->setStateSamplerAllocator([this](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<CountingUniformSampler>(s, sampler_seed_, &loop_);
  });
  si_->getControlSpace()->setControlSamplerAllocator([this](const oc::ControlSpace* c) -> oc::ControlSamplerPtr {
    return std::make_shared<SeededDiscreteControlSampler>(c, control_seed_);
  });
  loop_.log.reserve(problem.max_iterations);
  loop_.extension_iteration.reserve(static_cast<std::size_t>(problem.max_iterations) + 1);

  pdef_ = std::make_shared<ob::ProblemDefinition>(si_);
  goal_ = std::make_shared<ToleranceGoal>(si_, problem_, SuccessRule::kAnyVertexWithinTolerance, &loop_.log);
  pdef_->setGoal(goal_);
  pdef_->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si_));
  planner_ = std::make_shared<SeededSst>(si_);
  planner_->setGoalBias(0.0);
  planner_->setSelectionRadius(options.selection_radius);
  planner_->setPruningRadius(options.pruning_radius);
  planner_->setProblemDefinition(pdef_);
  planner_->setup();
}

OmplSstPlanner::~OmplSstPlanner() = default;

PlanOutcome OmplSstPlanner::plan(std::uint64_t seed) { return plan(Rng(seed).state()); }

PlanOutcome OmplSstPlanner::plan(const std::array<std::uint64_t, 4>& seed_words) {
  const int dim = problem_.space->dim;
  if (!state_valid(problem_, problem_.start))
    throw std::invalid_argument("the start is outside the state bounds or in collision");
  const auto planner_seed = static_cast<std::uint32_t>(seed_words[0]);
  sampler_seed_ = static_cast<std::uint32_t>(seed_words[1]);
  control_seed_ = static_cast<std::uint32_t>(seed_words[2]);
  planner_->clear();  // frees the last run's motions and samplers; solve() allocates them anew
  planner_->seed(planner_seed);
  loop_.clear();
  set_only_start(*pdef_, si_, problem_.start, dim);
  goal_->reset(problem_.start);

  PlanOutcome r;
  const auto t0 = std::chrono::steady_clock::now();
  // As the native planners: a start within tolerance succeeds before the first iteration.
  const bool run = !goal_->solved();
  if (run) {
    const std::int64_t budget = problem_.max_iterations;
    const Deadline deadline(t0, problem_.time_limit_s);
    planner_->solve(ob::PlannerTerminationCondition([this, budget, deadline, &r] {
      if (loop_.iterations >= budget) return true;
      r.timed_out = deadline.passed(loop_.iterations);
      return r.timed_out;
    }));
  }
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.iterations = static_cast<int>(loop_.iterations);
  r.collision_checks = loop_.collision_checks;
  read_run(run, &r);
  return r;
}

void OmplSstPlanner::read_run(bool ran_solve, PlanOutcome* r) {
  const int dim = problem_.space->dim;
  const Metric& metric = *problem_.metric;
  loop_.trim();
  const TreeLog& log = loop_.log;
  tree_ = log.tree(problem_.start, [dim](const ob::State* s) { return to_state(s, dim); });

  // Removed: added, but no longer among SST's motions. A freed state's address may come back for
  // a later vertex, so an address stands for the latest vertex logged with it.
  std::unordered_map<const ob::State*, int> id;
  for (std::size_t k = 0; k < log.vertices.size(); ++k) id[log.vertices[k]] = static_cast<int>(k) + 1;
  std::vector<std::uint8_t> live(static_cast<std::size_t>(tree_.size()), 0);
  live[0] = 1;  // the root's motion is never removed
  // Without a solve (the start at the goal) SST holds no motion, and the tree is the root.
  const std::vector<const ob::State*> motions =
      ran_solve ? planner_->motion_states() : std::vector<const ob::State*>{nullptr};
  for (const ob::State* s : motions)
    if (const auto it = id.find(s); it != id.end()) live[static_cast<std::size_t>(it->second)] = 1;
  for (int v = 1; v < tree_.size(); ++v)
    if (!live[static_cast<std::size_t>(v)]) tree_.remove(v);
  if (static_cast<int>(motions.size()) != tree_.live_vertices())
    throw std::logic_error("OMPL SST: " + std::to_string(motions.size()) + " motions, but the log has " +
                           std::to_string(tree_.live_vertices()) + " live vertices");
  witnesses_ = ran_solve ? planner_->witness_count() : 1;  // the root's, by convention

  // SST's solution is the first added vertex within tolerance of least cost (strictly cheaper
  // replaces); its cost is OMPL's, summed in the same order.
  std::vector<double> cost(static_cast<std::size_t>(tree_.size()), 0.0);
  int first = -1, best = -1, nearest = 0;
  double nearest_d = metric(problem_.start, problem_.goal);
  if (within_tolerance(*problem_.space, problem_.start, problem_.goal, problem_.goal_tolerance)) first = best = 0;
  for (int v = 1; v < tree_.size(); ++v) {
    const int p = tree_.parent[v];
    cost[v] = cost[p] + metric(tree_.state[p], tree_.state[v]);
    const double d = metric(tree_.state[v], problem_.goal);
    if (d < nearest_d) {
      nearest_d = d;
      nearest = v;
    }
    if (!within_tolerance(*problem_.space, tree_.state[v], problem_.goal, problem_.goal_tolerance)) continue;
    if (first < 0) first = v;
    if (best < 0 || cost[v] < cost[best]) best = v;
  }
  r->success = best >= 0;
  r->goal_vertex = r->success ? best : nearest;
  r->goal_distance = metric(tree_.state[r->goal_vertex], problem_.goal);
  if (!r->success) return;
  if (best > 0 && cost[best] != planner_->best_cost())
    throw std::logic_error("OMPL SST: the best cost read from the log differs from OMPL's");
  r->path = tree_.path_to(best);
  r->first_path = tree_.path_to(first);
  r->first_solution_iteration = first == 0 ? 0 : loop_.extension_iteration[static_cast<std::size_t>(first) - 1];
}

}  // namespace rrtbench::omplbridge
