#pragma once
// rrtbench's problem planned by OMPL's control::RRT (OMPL 1.5): the scenario's state space and
// metric, a discrete control space of the model's inputs, the model as state propagator, the
// world as validity checker, MSL's SelectInput as directed control sampler, OMPL's default
// nearest-neighbour structure (GNAT for a metric space), and the scenario's goal test.
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "core/random.h"
#include "core/planning/planner.h"
#include "core/samplers/sampler.h"
#include "ompl_bridge/msl_select_input.h"
#include "ompl_bridge/tolerance_goal.h"

namespace ompl::base {
class ProblemDefinition;
}
namespace ompl::control {
class SpaceInformation;
}

namespace rrtbench::omplbridge {

class SeededRrt;

/// The OMPL this was built with, "1.5.2".
std::string ompl_version();
/// "ompl::control::RRT (OMPL 1.5.2)", for records and tables.
std::string planner_name();

struct OmplOptions {
  double step_s = 1.0;         // the scenario's planner step
  SuccessRule rule = SuccessRule::kMslNearestVertex;
};

class OmplPlanner {
 public:
  /// All objects `problem` refers to must outlive the planner.
  OmplPlanner(const Problem& problem, const OmplOptions& options);
  ~OmplPlanner();
  OmplPlanner(const OmplPlanner&) = delete;
  OmplPlanner& operator=(const OmplPlanner&) = delete;

  /// OMPL's sampling: its uniform sampler and, with probability goal_bias, the goal (control::RRT's
  /// goal biasing), on RNGs seeded from `seed`. Deterministic in (problem, goal_bias, seed).
  PlanOutcome plan(std::uint64_t seed, double goal_bias);
  /// The same on RNGs seeded from a run generator's state words (Rng::state(), at the run's
  /// start): plan(seed, b) is plan(Rng(seed).state(), b).
  PlanOutcome plan(const std::array<std::uint64_t, 4>& seed_words, double goal_bias);
  /// rrtbench's sampling: every x_rand drawn by `sampler` from `rng`, as rrtbench's Rrt::plan.
  PlanOutcome plan(Sampler& sampler, Rng& rng);

  /// The last run's tree in rrtbench's numbering, rebuilt from the extension log when first
  /// asked for (outside the run's time); valid until the next plan().
  const Tree& tree() const;
  const Problem& problem() const { return problem_; }
  /// The start of the next plan(): the problem's until set (a random query's, through the engine).
  void set_start(const State& start) { problem_.start = start; }

 private:
  PlanOutcome solve();

  Problem problem_;
  OmplOptions options_;
  LoopCounters counters_;
  TreeLog log_;
  mutable Tree tree_;
  mutable bool tree_built_ = false;
  // What the state sampler allocator hands control::RRT for the next solve.
  Sampler* sampler_ = nullptr;
  Rng* rng_ = nullptr;
  std::uint32_t uniform_seed_ = 0;

  std::shared_ptr<ompl::control::SpaceInformation> si_;
  std::shared_ptr<ompl::base::ProblemDefinition> pdef_;
  std::shared_ptr<ToleranceGoal> goal_;
  std::shared_ptr<SeededRrt> planner_;
};

}  // namespace rrtbench::omplbridge
