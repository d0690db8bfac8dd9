#pragma once
// rrtbench's problem planned by OMPL's control::SST (OMPL 1.5.2), on the space information
// control::RRT uses here (make_space_information: the scenario's state space with the task metric
// as distance, a discrete control space of the model's inputs, the model as propagator for one
// planner step, the world as validity checker), with:
//  - selection radius delta_BN and pruning radius delta_s from OmplSstOptions;
//  - goal bias 0 and min = max control duration 1: every iteration draws x_rand from OMPL's
//    uniform sampler, one input uniformly, and propagates it one planner step (the native sst's
//    random_input extension);
//  - OMPL's default objective, path length under the state space's distance (set explicitly:
//    SST::setup would install the same PathLengthOptimizationObjective with a warning), so a
//    vertex's cost is its parent's plus metric(parent, vertex);
//  - the goal ToleranceGoal under any_vertex_within_tolerance: SST keeps the least-cost added
//    vertex within tolerance as its solution;
//  - the budget: problem.max_iterations iterations, all of them run (SST is anytime; OMPL's
//    objective threshold 0 is never met by a path length).
// Every RNG the run draws from (SST's own, the state sampler's, the control sampler's) is
// seeded from the run's seed, never from OMPL's process-wide seed.
//
// OMPL 1.5.2's SST never prunes: since commit 467bf41 (2018) the loop that should deactivate a
// dominated representative and remove it tests `inactive_` before setting it, so it never runs.
// A new vertex still joins only when it opens a witness or beats the witness's representative,
// but the vertex it beat stays active, selectable and in the tree (docs/ompl-comparison.md, SST).
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "core/json_reader.h"
#include "core/planning/planner.h"
#include "ompl_bridge/sst_probes.h"
#include "ompl_bridge/tolerance_goal.h"

namespace ompl::base {
class ProblemDefinition;
}

namespace rrtbench::omplbridge {

class SeededSst;

/// "ompl::control::SST (OMPL 1.5.2)", for records and tables.
std::string sst_planner_name();

/// Invariants: step_s > 0; both radii > 0 and finite (task-metric units).
struct OmplSstOptions {
  double step_s = 1.0;            // the scenario's planner step, s
  double selection_radius = 0.0;  // delta_BN: best-near selection among vertices this near x_rand
  double pruning_radius = 0.0;    // delta_s: a witness's radius
};

/// /planner/sst as the OMPL side reads it.
struct SstSection {
  OmplSstOptions options;
  /// The native planner's extension, "select_input" (the default) or "random_input". OMPL's SST
  /// always extends by one random input, so it is the native sst's counterpart only with
  /// random_input.
  std::string extension;
};

/// Reads {"selection_radius": d_BN, "pruning_radius": d_s, "extension": ...} (the native sst's
/// section; extension optional). Throws std::invalid_argument naming the offending key.
SstSection read_sst_section(const Json& section, double step_s);

class OmplSstPlanner {
 public:
  /// All objects `problem` refers to must outlive the planner. Throws std::invalid_argument when
  /// the options break their invariants.
  OmplSstPlanner(const Problem& problem, const OmplSstOptions& options);
  ~OmplSstPlanner();
  OmplSstPlanner(const OmplSstPlanner&) = delete;
  OmplSstPlanner& operator=(const OmplSstPlanner&) = delete;

  /// One run of problem.max_iterations iterations (0 when the start satisfies the goal) on RNGs
  /// seeded from `seed`; deterministic in (problem, options, seed). Throws std::invalid_argument
  /// when the start is outside the bounds or in collision.
  ///  - success: some added vertex (or the start) is within the goal tolerance;
  ///  - path: root .. the least-cost such vertex (SST's solution; ties keep the earlier), and
  ///    goal_vertex its end; on a failure goal_vertex is the vertex nearest the goal;
  ///  - first_path / first_solution_iteration: the first such vertex and its iteration;
  ///  - iterations: x_rand draws, which are SST's iterations;
  ///  - collision_checks: validity tests of propagated states, one per iteration;
  ///  - time_s: SST::solve alone.
  /// The best cost is checked against OMPL's own (std::logic_error if they differ).
  PlanOutcome plan(std::uint64_t seed);
  /// The same on RNGs seeded from a run generator's state words (Rng::state(), at the run's
  /// start): plan(seed) is plan(Rng(seed).state()).
  PlanOutcome plan(const std::array<std::uint64_t, 4>& seed_words);

  /// The last run's tree in rrtbench's numbering: the root 0, then every vertex SST added, in
  /// order, with its parent, input and x_rand; a vertex no longer among SST's motions at the end
  /// is marked removed (never, with OMPL 1.5.2). Valid until the next plan().
  const Tree& tree() const { return tree_; }
  /// The witnesses at the end of the last run (1 when the start was at the goal): with pruning,
  /// the most vertices that could stay active; tree().live_vertices() - witnesses() vertices
  /// were beaten by a cheaper one.
  int witnesses() const { return witnesses_; }
  const Problem& problem() const { return problem_; }
  /// The start of the next plan(): the problem's until set (a random query's, through the engine).
  void set_start(const State& start) { problem_.start = start; }
  const OmplSstOptions& options() const { return options_; }

 private:
  /// Builds tree_ from the log and the motions SST still holds (`ran_solve`: whether solve()
  /// ran); fills the outcome's goal and path fields.
  void read_run(bool ran_solve, PlanOutcome* r);

  Problem problem_;
  OmplSstOptions options_;
  SstLoop loop_;
  Tree tree_;
  int witnesses_ = 0;
  std::uint32_t sampler_seed_ = 0;
  std::uint32_t control_seed_ = 0;

  std::shared_ptr<ompl::control::SpaceInformation> si_;
  std::shared_ptr<ompl::base::ProblemDefinition> pdef_;
  std::shared_ptr<ToleranceGoal> goal_;
  std::shared_ptr<SeededSst> planner_;
};

}  // namespace rrtbench::omplbridge
