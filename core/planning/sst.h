#pragma once
// SST, the planner "sst": Stable Sparse RRT (Li, Littlefield and Bekris 2016, "Asymptotically
// optimal sampling-based kinodynamic planning", Algorithms 3-6), the way OMPL's control::SST
// runs it, on this project's problems (docs/SST.md). Per iteration:
//  1. x_rand from the sampler;
//  2. best-near selection: among the ACTIVE vertices with metric(v, x_rand) <= selection_radius,
//     the one of least cost (ties: the earliest id); when there is none, the nearest active
//     vertex (ties: the earliest id);
//  3. extension from x_sel: MSL's SelectInput (core/planning/select_input.h), or one random
//     input for one planner step; a failed extension adds nothing;
//  4. cost(x_new) = cost(x_sel) + metric(x_sel, x_new): OMPL's default objective, path length
//     under the state space's distance, here the task metric;
//  5. the witness nearest x_new; beyond pruning_radius x_new becomes a new witness without a
//     representative. x_new joins the tree (active) when the witness has no representative or
//     x_new is strictly cheaper than it; the old representative then leaves the active set and,
//     childless, is pruned (Tree::remove), and so on up the tree while the parent is inactive and
//     childless (never the root). Otherwise x_new is dropped;
//  6. the any-vertex goal rule: an added x_new within the goal tolerance that is cheaper than the
//     best solution so far (or the first) becomes the best solution.
// The whole budget runs (SST is anytime), failed iterations included; a start that already
// satisfies the goal succeeds with 0 iterations and the path {0}.
//
// Pruned vertices stay in the tree's arrays (ids stay valid, data stays readable), so a
// solution's path can still be read after its vertices were pruned; live_vertices() is the tree
// as it stands. Nothing allocates after construction except the outcome's two path vectors,
// built once at the end of a successful run.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/json_reader.h"
#include "core/nearest_kdtree.h"
#include "core/planning/planner.h"
#include "core/planning/select_input.h"

namespace rrtbench {

/// How SST extends from the selected vertex.
enum class SstExtension {
  /// MSL's SelectInput towards x_rand over every input, exactly as Rrt::select_input.
  kSelectInput,
  /// One input drawn uniformly (uniform_below(rng, input_count)), one planner step, one validity
  /// test: OMPL control::SST with min = max control duration 1.
  kRandomInput,
};

/// "select_input" / "random_input".
const char* sst_extension_name(SstExtension e);
/// The inverse of sst_extension_name; nothing for any other text.
std::optional<SstExtension> parse_sst_extension(std::string_view name);

/// SST's parameters (JSON: /planner/sst). Invariants: both radii > 0 and finite.
struct SstParams {
  /// delta_BN, task-metric units: best-near selection takes the cheapest active vertex this
  /// close to x_rand.
  double selection_radius = 0.0;
  /// delta_s, task-metric units: a witness stands for the ball of this radius round it, which
  /// keeps at most one active vertex, the cheapest that reached it.
  double pruning_radius = 0.0;
  SstExtension extension = SstExtension::kSelectInput;
};

/// Reads /planner/sst: both radii required (> 0, finite), extension optional, nothing else.
/// Every problem goes to ctx at its pointer; nothing is returned when there was one.
std::optional<SstParams> read_sst_params(const JsonContext& ctx, const Json& section,
                                         const std::string& pointer);

/// Buffers are sized once (max_iterations + 1 vertices and witnesses), reused across runs.
class Sst final : public Planner {
 public:
  /// Throws std::invalid_argument when the problem or the parameters break their invariants.
  Sst(const Problem& problem, const SstParams& params);

  const SstParams& params() const { return params_; }

  /// Step 2 (best-near selection) over the active vertices of the last run's tree, as it stood
  /// at the end of the run. Precondition: a run has been made (the root is always active).
  int best_near(const State& x_rand) const;

  // The last run's bookkeeping, by vertex id v < tree().size() and witness index w.
  /// Sum of the metric over the edges from the root to v.
  double cost(int v) const { return cost_[v]; }
  /// Whether v is in the active set (the representative of its witness).
  bool active(int v) const { return active_slot_[v] >= 0; }
  /// The witness v was compared with (and represented) when it was added; the root's is 0.
  int witness_of(int v) const { return witness_of_[v]; }
  /// Live children of v.
  int children(int v) const { return children_[v]; }
  int active_count() const { return static_cast<int>(active_.size()); }
  int witness_count() const { return static_cast<int>(witness_point_.size()); }
  const State& witness_point(int w) const { return witness_point_[w]; }
  /// The witness's representative, always active (a witness gets one in the iteration that
  /// creates it).
  int representative(int w) const { return witness_rep_[w]; }

 private:
  PlanOutcome do_plan(const State& start, Sampler& sampler, Rng& rng) override;
  /// Step 3: false when the extension yields no state (then nothing is added).
  bool extend(const State& x_sel, const State& x_rand, Rng& rng, State* x_new, int* input,
              std::int64_t* checks);
  void activate(int v);
  void deactivate(int v);
  /// Removes v (inactive) when childless, then its ancestors while inactive and childless.
  void prune(int v);

  struct ActiveVertex {
    State state;
    double cost;
    int id;
  };

  SstParams params_;
  Candidates candidates_;               // SelectInput scratch, one per input
  std::vector<double> cost_;            // per vertex
  std::vector<int> children_;           // per vertex: live children
  std::vector<int> witness_of_;         // per vertex
  std::vector<int> active_slot_;        // per vertex: index in active_, -1 when inactive
  std::vector<ActiveVertex> active_;    // compact, unordered (swap-remove)
  NearestKdTree witness_index_;         // insert-only: witnesses are never removed
  std::vector<State> witness_point_;    // per witness
  std::vector<int> witness_rep_;        // per witness, -1 for none
};

}  // namespace rrtbench
