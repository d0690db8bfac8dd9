// SST (core/planning/sst.h): against Rrt as an oracle when nothing is pruned, the tree's
// invariants when pruning is real, best-near selection against a direct scan (also on a grid
// where ties are everywhere), replay, the allocation-free loop, random_input, and the
// /planner/sst section's diagnostics.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "core/planning/planner_registry.h"
#include "core/planning/rrt.h"
#include "core/planning/sst.h"
#include "core/samplers/discrete_draw.h"
#include "core/samplers/sampler_registry.h"
#include "test_support.h"

#include "allocation_counter.h"

namespace rrtbench {
namespace {

using testing::load_or_die;
using testing::source_path;
using testing::tree_hash;

// Task 1's radii for the tests that need real pruning: a reverse step (0.01 m/s for 0.4 s) is
// about 0.0015 in the task metric, a fast forward step about 0.0075, so these witnesses are a
// step apart and prune (measured on seeds 1-6: 68-99 vertices pruned a run, 4 successes).
constexpr SstParams kTask1Params{.selection_radius = 0.003, .pruning_radius = 0.0015};

std::unique_ptr<Sampler> uniform_sampler(const Scenario& s) {
  return sampler_spec("uniform").make({&s.space, s.goal, s.planner.goal_bias});
}

Scenario unreachable(Scenario s) {
  for (int i = 0; i < s.space.dim; ++i) s.planner.goal_tolerance[i] = 1e-12;
  return s;
}

// ---------------------------------------------------------------------------------------------
// Oracle: with radii far below any step, nothing is ever pruned and best-near selection is the
// nearest vertex, so SST grows RRT's tree from the same draws.

// Vertex by vertex, the first n vertices of two trees.
void expect_same_vertices(const Tree& a, const Tree& b, int n) {
  ASSERT_LE(n, a.size());
  ASSERT_LE(n, b.size());
  for (int v = 0; v < n; ++v) {
    ASSERT_EQ(a.state[v], b.state[v]) << "vertex " << v;
    ASSERT_EQ(a.parent[v], b.parent[v]) << "vertex " << v;
    ASSERT_EQ(a.input[v], b.input[v]) << "vertex " << v;
    ASSERT_EQ(a.sample[v], b.sample[v]) << "vertex " << v;
  }
}

// min_compared: the vertices compared over the four seeds must add up to at least this.
void expect_rrt_tree_up_to_first_success(const char* file, int min_compared) {
  const Scenario s = load_or_die(file);
  const ScenarioSetup setup = build_setup(s);
  const Problem p = setup.problem(s);
  Rrt rrt(p);
  Sst sst(p, SstParams{.selection_radius = 1e-12, .pruning_radius = 1e-12});
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    auto sampler_a = uniform_sampler(s), sampler_b = uniform_sampler(s);
    Rng rng_a(seed), rng_b(seed);
    const PlanOutcome r = rrt.plan(s.start, *sampler_a, rng_a);
    const PlanOutcome q = sst.plan(s.start, *sampler_b, rng_b);
    EXPECT_EQ(sst.tree().removed_count, 0) << "seed " << seed;
    // Up to the iteration where either succeeds first: RRT stops there; SST's any-vertex rule can
    // only see a solution first (RRT's solution vertex is within tolerance when it is added).
    int n = rrt.tree().size();
    if (q.success) {
      n = std::min(n, q.first_path.back() + 1);
      if (r.success) {
        EXPECT_LE(q.first_solution_iteration, r.iterations) << "seed " << seed;
      }
    }
    expect_same_vertices(rrt.tree(), sst.tree(), n);
    if (r.success && q.success && q.first_solution_iteration == r.iterations) {
      EXPECT_EQ(q.first_path, r.path) << "seed " << seed;
    }
    compared += n;
  }
  EXPECT_GE(compared, min_compared);
}

TEST(SstOracle, TinyRadiiGrowRrtsTreeOnTask1) {
  expect_rrt_tree_up_to_first_success("scenarios/task1.json", 20000);  // measured 26,366
}

TEST(SstOracle, TinyRadiiGrowRrtsTreeOnTask5) {
  expect_rrt_tree_up_to_first_success("scenarios/task5.json", 1000);  // measured 1,265
}

TEST(SstOracle, TinyRadiiGrowRrtsWholeTreeWhenNeitherSucceeds) {
  // With an unreachable goal RRT runs its whole budget too, so the trees agree to the end.
  const Scenario s = unreachable(load_or_die("scenarios/task1.json"));
  const ScenarioSetup setup = build_setup(s);
  Problem p = setup.problem(s);
  p.max_iterations = 3000;
  Rrt rrt(p);
  Sst sst(p, SstParams{.selection_radius = 1e-12, .pruning_radius = 1e-12});
  auto sampler = sampler_spec("goal-bias").make({&s.space, s.goal, s.planner.goal_bias});
  Rng rng_a(11), rng_b(11);
  const PlanOutcome r = rrt.plan(s.start, *sampler, rng_a);
  const PlanOutcome q = sst.plan(s.start, *sampler, rng_b);
  ASSERT_FALSE(r.success);
  ASSERT_FALSE(q.success);
  EXPECT_EQ(q.iterations, r.iterations);
  ASSERT_EQ(sst.tree().size(), rrt.tree().size());
  expect_same_vertices(rrt.tree(), sst.tree(), rrt.tree().size());
  EXPECT_EQ(q.collision_checks, r.collision_checks);
  EXPECT_EQ(q.goal_vertex, r.goal_vertex);
  EXPECT_EQ(q.goal_distance, r.goal_distance);
}

// ---------------------------------------------------------------------------------------------
// Invariants with real pruning.

void expect_invariants(const Sst& sst, const Problem& p, const PlanOutcome& r) {
  const Tree& t = sst.tree();
  const Metric& metric = *p.metric;
  const SstParams& params = sst.params();
  ASSERT_FALSE(t.removed[0]);
  ASSERT_TRUE(sst.active(0));
  EXPECT_EQ(sst.cost(0), 0.0);
  EXPECT_EQ(r.iterations, p.max_iterations);  // anytime: the whole budget runs

  std::vector<int> live_children(t.size(), 0);
  int removed = 0, active = 0;
  for (int v = 0; v < t.size(); ++v) {
    removed += t.removed[v];
    active += sst.active(v);
    if (sst.active(v)) {
      EXPECT_FALSE(t.removed[v]) << "vertex " << v;
    }
    if (v == 0) continue;
    const int u = t.parent[v];
    ASSERT_GE(u, 0);
    ASSERT_LT(u, v);
    if (!t.removed[v]) {
      EXPECT_FALSE(t.removed[u]) << "live vertex " << v << " has a pruned parent " << u;
      ++live_children[u];
    }
    // Costs are the metric summed along the tree's edges, exactly as best_cost sums them.
    EXPECT_EQ(sst.cost(v), sst.cost(u) + metric(t.state[u], t.state[v])) << "vertex " << v;
    EXPECT_EQ(t.state[v], p.model->propagate(t.state[u], t.input[v])) << "vertex " << v;
    EXPECT_TRUE(state_valid(p, t.state[v])) << "vertex " << v;
    // A vertex lies in the ball of the witness it was compared with.
    EXPECT_LE(metric(t.state[v], sst.witness_point(sst.witness_of(v))), params.pruning_radius);
  }
  EXPECT_EQ(removed, t.removed_count);
  EXPECT_EQ(active, sst.active_count());
  for (int v = 0; v < t.size(); ++v) {
    if (t.removed[v]) {
      EXPECT_EQ(live_children[v], 0) << "pruned vertex " << v << " has live children";
      continue;
    }
    EXPECT_EQ(sst.children(v), live_children[v]) << "vertex " << v;
    // Pruning is complete: an inactive vertex survives only as an inner vertex.
    if (!sst.active(v)) {
      EXPECT_GT(live_children[v], 0) << "inactive leaf " << v << " not pruned";
    }
  }
  // One active representative per witness, and it is the witness's representative.
  std::vector<int> actives_of(sst.witness_count(), 0);
  for (int v = 0; v < t.size(); ++v) {
    if (!sst.active(v)) continue;
    ++actives_of[sst.witness_of(v)];
    EXPECT_EQ(sst.representative(sst.witness_of(v)), v) << "vertex " << v;
  }
  for (int w = 0; w < sst.witness_count(); ++w) {
    EXPECT_EQ(actives_of[w], 1) << "witness " << w;
    EXPECT_TRUE(sst.active(sst.representative(w))) << "witness " << w;
  }
  // A witness takes a vertex only when it is strictly cheaper than the one it has, so the
  // costs of its vertices strictly decrease in id order and the representative is the last.
  std::vector<int> last_of(sst.witness_count(), -1);
  for (int v = 0; v < t.size(); ++v) {
    int& last = last_of[sst.witness_of(v)];
    if (last >= 0) {
      EXPECT_LT(sst.cost(v), sst.cost(last)) << "vertex " << v << " after " << last;
    }
    last = v;
  }
  for (int w = 0; w < sst.witness_count(); ++w)
    EXPECT_EQ(sst.representative(w), last_of[w]) << "witness " << w;
  // Witnesses are more than pruning_radius apart (each was beyond the nearest one so far).
  for (int a = 0; a < sst.witness_count(); ++a)
    for (int b = 0; b < a; ++b)
      ASSERT_GT(metric(sst.witness_point(a), sst.witness_point(b)), params.pruning_radius)
          << "witnesses " << a << " and " << b;

  if (!r.success) {
    EXPECT_TRUE(r.path.empty());
    EXPECT_EQ(r.first_solution_iteration, -1);
    int nearest = 0;
    for (int v = 1; v < t.size(); ++v)
      if (metric(t.state[v], p.goal) < metric(t.state[nearest], p.goal)) nearest = v;
    EXPECT_EQ(r.goal_vertex, nearest);
    EXPECT_EQ(r.goal_distance, metric(t.state[nearest], p.goal));
    return;
  }
  // The best solution is the earliest of the cheapest vertices ever added within tolerance.
  int best = -1;
  for (int v = 0; v < t.size(); ++v)
    if (within_tolerance(*p.space, t.state[v], p.goal, p.goal_tolerance) &&
        (best < 0 || sst.cost(v) < sst.cost(best)))
      best = v;
  EXPECT_EQ(r.goal_vertex, best);
  EXPECT_EQ(r.goal_distance, metric(t.state[best], p.goal));
  for (const std::vector<int>* path : {&r.path, &r.first_path}) {
    ASSERT_FALSE(path->empty());
    EXPECT_EQ(path->front(), 0);
    EXPECT_TRUE(within_tolerance(*p.space, t.state[path->back()], p.goal, p.goal_tolerance));
    double cost = 0.0;
    for (std::size_t i = 1; i < path->size(); ++i) {
      EXPECT_EQ(t.parent[(*path)[i]], (*path)[i - 1]);
      cost += metric(t.state[(*path)[i - 1]], t.state[(*path)[i]]);
    }
    EXPECT_EQ(cost, sst.cost(path->back()));
  }
  EXPECT_EQ(r.path.back(), r.goal_vertex);
  EXPECT_LE(sst.cost(r.path.back()), sst.cost(r.first_path.back()));
  EXPECT_GE(r.first_solution_iteration, 1);
  EXPECT_LE(r.first_solution_iteration, r.iterations);
}

TEST(Sst, TreeInvariantsHoldOnTask1WithRealRadii) {
  const Scenario s = load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  const Problem p = setup.problem(s);
  Sst sst(p, kTask1Params);
  auto sampler = uniform_sampler(s);
  int successes = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    Rng rng(seed);
    const PlanOutcome r = sst.plan(s.start, *sampler, rng);
    SCOPED_TRACE("seed " + std::to_string(seed));
    // The radii must really prune, or the invariants say little.
    EXPECT_GT(sst.tree().removed_count, 40);
    EXPECT_LT(sst.active_count(), sst.tree().live_vertices());
    expect_invariants(sst, p, r);
    successes += r.success;
  }
  EXPECT_GE(successes, 2);  // measured: 3 of 4
}

TEST(Sst, TreeInvariantsHoldWithRandomInputOnTask1) {
  const Scenario s = load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  const Problem p = setup.problem(s);
  SstParams params = kTask1Params;
  params.extension = SstExtension::kRandomInput;
  Sst sst(p, params);
  auto sampler = uniform_sampler(s);
  Rng rng(2);
  const PlanOutcome r = sst.plan(s.start, *sampler, rng);
  EXPECT_GT(sst.tree().removed_count, 100);
  expect_invariants(sst, p, r);
}

TEST(Sst, TreeInvariantsHoldOnTask5AndSolutionsImprove) {
  const Scenario s = load_or_die("scenarios/task5.json");
  const ScenarioSetup setup = build_setup(s);
  const Problem p = setup.problem(s);
  Sst sst(p, SstParams{.selection_radius = 0.08, .pruning_radius = 0.04});
  auto sampler = uniform_sampler(s);
  int improved = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    Rng rng(seed);
    const PlanOutcome r = sst.plan(s.start, *sampler, rng);
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_GT(sst.tree().removed_count, 5);
    expect_invariants(sst, p, r);
    improved += r.success && r.path != r.first_path;
  }
  // The anytime part: later solutions replace the first (measured: 7 of 10 seeds improve).
  EXPECT_GE(improved, 1);
}

// ---------------------------------------------------------------------------------------------
// Best-near selection against a direct scan over the active vertices in id order.

int scan_best_near(const Sst& sst, const Metric& metric, const State& q) {
  const Tree& t = sst.tree();
  int best = -1, nearest = -1;
  for (int v = 0; v < t.size(); ++v) {
    if (!sst.active(v)) continue;
    const double d = metric(t.state[v], q);
    if (d <= sst.params().selection_radius && (best < 0 || sst.cost(v) < sst.cost(best))) best = v;
    if (nearest < 0 || d < metric(t.state[nearest], q)) nearest = v;
  }
  return best >= 0 ? best : nearest;
}

TEST(SstBestNear, MatchesADirectScanOnTask1) {
  const Scenario s = load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  const Problem p = setup.problem(s);
  auto sampler = uniform_sampler(s);
  for (double scale : {1.0, 10.0}) {  // 10x: many actives within the selection radius
    SstParams params = kTask1Params;
    params.selection_radius *= scale;
    Sst sst(p, params);
    Rng rng(7);
    sst.plan(s.start, *sampler, rng);
    ASSERT_GT(sst.tree().removed_count, 0);
    int within = 0;
    Rng queries(8);
    for (int k = 0; k < 3000; ++k) {
      // Half uniform, half close to an active vertex (so the radius branch is exercised).
      State q = sampler->sample(queries);
      if (k % 2) {
        const int v = static_cast<int>(uniform_below(queries, sst.tree().size()));
        q = sst.tree().state[v];
        q[0] += queries.uniform(-1, 1) * 0.002;
        q[1] += queries.uniform(-1, 1) * 0.002;
      }
      const int expected = scan_best_near(sst, setup.metric, q);
      ASSERT_EQ(sst.best_near(q), expected) << "query " << k << ", scale " << scale;
      within += setup.metric(sst.tree().state[expected], q) <= params.selection_radius;
    }
    EXPECT_GT(within, 300) << "scale " << scale;
  }
}

// A model on a grid of exact binary fractions: four moves of 0.25 m along x or y, heading kept.
// With an L1 metric over (x, y), costs and distances are exact, so ties are everywhere, and
// shorter routes to a grid point keep replacing longer ones (pruning, swap-removes).
class GridModel final : public Model {
 public:
  int state_dim() const override { return 3; }
  int input_count() const override { return 4; }
  State derivative(const State&, int) const override { return {}; }
  State propagate(const State& x, int input) const override {
    State y = x;
    y[input / 2] += input % 2 ? -0.25 : 0.25;
    return y;
  }
  void propagate_all(const State& x, std::span<State> out) const override {
    for (int i = 0; i < 4; ++i) out[i] = propagate(x, i);
  }
};

// Samples on a 0.125 m grid over the bounds.
class GridSampler final : public Sampler {
 public:
  explicit GridSampler(const StateSpace& space) : space_(space) {}
  State sample(Rng& rng) override {
    State s{};
    for (int i = 0; i < 2; ++i)
      s[i] = space_.lower[i] + 0.125 * static_cast<double>(uniform_below(
                                            rng, static_cast<std::uint64_t>(
                                                     (space_.upper[i] - space_.lower[i]) / 0.125) + 1));
    return s;
  }

 private:
  const StateSpace& space_;
};

struct GridFixture {
  StateSpace space;
  World world{Rect{0, 0, 8, 8}, {}, FootprintDef{}};
  GridModel model;
  Metric metric;
  Problem problem;
  GridFixture() {
    space.dim = 3;
    space.names = {"x_m", "y_m", "theta_rad"};
    space.is_angle = {false, false, true};
    space.lower = {1.0, 1.0, -std::numbers::pi};
    space.upper = {7.0, 7.0, std::numbers::pi};
    metric.dim = 3;
    metric.is_angle[2] = true;
    metric.term_weight = {1.0, 1.0, 0.0};  // L1 over (x, y)
    problem.model = &model;
    problem.world = &world;
    problem.space = &space;
    problem.metric = &metric;
    problem.start = {4.0, 4.0, 0.0};
    problem.goal = {6.5, 1.5, 0.0};
    problem.goal_tolerance = {1e-9, 1e-9, 1.0};
    problem.max_iterations = 3000;
  }
};

TEST(SstBestNear, MatchesADirectScanWhereTiesAreEverywhere) {
  GridFixture f;
  GridSampler sampler(f.space);
  int improved = 0;  // runs whose best solution is cheaper than their first (measured: 2 of 6)
  for (SstExtension extension : {SstExtension::kSelectInput, SstExtension::kRandomInput}) {
    for (double radius : {0.25, 0.5, 1.0}) {
      Sst sst(f.problem, SstParams{.selection_radius = radius, .pruning_radius = 0.1,
                                   .extension = extension});
      Rng rng(5);
      const PlanOutcome r = sst.plan(f.problem.start, sampler, rng);
      SCOPED_TRACE(std::string(sst_extension_name(extension)) + ", radius " + std::to_string(radius));
      // Replacements happened, so the active list is out of id order.
      ASSERT_GT(sst.tree().size() - sst.active_count(), 30);
      improved += r.success && r.path != r.first_path;
      expect_invariants(sst, f.problem, r);
      Rng queries(6);
      int cost_ties = 0;
      for (int k = 0; k < 2000; ++k) {
        const State q = sampler.sample(queries);
        const int expected = scan_best_near(sst, f.metric, q);
        ASSERT_EQ(sst.best_near(q), expected) << "query " << k;
        // Count queries where another active vertex within the radius has the same cost.
        for (int v = 0; v < sst.tree().size(); ++v)
          if (v != expected && sst.active(v) && f.metric(sst.tree().state[v], q) <= radius &&
              sst.cost(v) == sst.cost(expected)) {
            ++cost_ties;
            break;
          }
      }
      EXPECT_GT(cost_ties, 200);
    }
  }
  EXPECT_GE(improved, 1);
}

// ---------------------------------------------------------------------------------------------

struct RunPrint {
  bool success;
  int goal_vertex;
  double goal_distance;
  std::vector<int> path, first_path;
  int first_solution_iteration;
  std::int64_t checks;
  std::uint64_t hash;
  std::vector<std::uint8_t> removed;
  bool operator==(const RunPrint&) const = default;
};

RunPrint run_print(Sst& sst, const Scenario& s, Sampler& sampler, std::uint64_t seed) {
  Rng rng(seed);
  const PlanOutcome r = sst.plan(s.start, sampler, rng);
  return {r.success, r.goal_vertex, r.goal_distance, r.path, r.first_path,
          r.first_solution_iteration, r.collision_checks, tree_hash(sst.tree()),
          sst.tree().removed};
}

TEST(Sst, SameSeedSameRunOtherSeedOtherRun) {
  const Scenario s = load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  auto sampler = sampler_spec("goal-bias").make({&s.space, s.goal, s.planner.goal_bias});
  for (SstExtension extension : {SstExtension::kSelectInput, SstExtension::kRandomInput}) {
    SstParams params = kTask1Params;
    params.extension = extension;
    Sst a(setup.problem(s), params), b(setup.problem(s), params);
    const RunPrint first = run_print(a, s, *sampler, 42);
    run_print(a, s, *sampler, 43);                       // buffers reused by another run
    EXPECT_TRUE(first == run_print(a, s, *sampler, 42));  // ... leave nothing behind
    EXPECT_TRUE(first == run_print(b, s, *sampler, 42));  // a fresh planner agrees
    EXPECT_NE(first.hash, run_print(b, s, *sampler, 43).hash);
  }
}

TEST(Sst, HotLoopAllocatesNothing) {
  const Scenario s = load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  auto sampler = uniform_sampler(s);
  const Scenario never = unreachable(s);
  Sst reachable(setup.problem(s), kTask1Params), hopeless(setup.problem(never), kTask1Params);
  Rng warm(1);
  reachable.plan(s.start, *sampler, warm);
  hopeless.plan(s.start, *sampler, warm);
  // Without a solution, nothing at all.
  Rng rng(3);
  long before = testing::allocation_count();
  const PlanOutcome none = hopeless.plan(s.start, *sampler, rng);
  EXPECT_EQ(testing::allocation_count() - before, 0);
  EXPECT_FALSE(none.success);
  // With one, exactly the outcome's two paths, each allocated once at the end of the run,
  // whatever the number of solutions found on the way.
  for (std::uint64_t seed : {1, 2, 3}) {
    Rng r(seed);
    before = testing::allocation_count();
    const PlanOutcome o = reachable.plan(s.start, *sampler, r);
    EXPECT_EQ(testing::allocation_count() - before, o.success ? 2 : 0) << "seed " << seed;
  }
}

TEST(Sst, RunsTheWholeBudgetAndStopsOnlyAtAStartInTheGoal) {
  const Scenario s = load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  auto sampler = uniform_sampler(s);
  {
    Sst sst(setup.problem(s, s.goal), kTask1Params);
    Rng rng(1);
    const PlanOutcome r = sst.plan(s.goal, *sampler, rng);
    EXPECT_TRUE(r.success);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ(r.path, std::vector<int>{0});
    EXPECT_EQ(r.first_path, std::vector<int>{0});
    EXPECT_EQ(r.first_solution_iteration, 0);
    EXPECT_EQ(r.goal_vertex, 0);
    EXPECT_EQ(sst.tree().size(), 1);
  }
  {
    Problem p = setup.problem(s);
    p.max_iterations = 0;
    Sst sst(p, kTask1Params);
    Rng rng(1);
    const PlanOutcome r = sst.plan(s.start, *sampler, rng);
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ(sst.tree().size(), 1);
  }
  {
    Problem p = setup.problem(s);
    p.max_iterations = 1500;
    Sst sst(p, kTask1Params);
    Rng rng(1);
    const PlanOutcome r = sst.plan(s.start, *sampler, rng);
    EXPECT_EQ(r.iterations, 1500);
    EXPECT_LT(sst.tree().size(), 1501);  // some iterations add nothing
  }
}

TEST(Sst, RandomInputTestsOneCandidatePerIteration) {
  const Scenario s = load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  SstParams params = kTask1Params;
  params.extension = SstExtension::kRandomInput;
  Sst sst(setup.problem(s), params);
  auto sampler = uniform_sampler(s);
  Rng rng(4);
  const PlanOutcome r = sst.plan(s.start, *sampler, rng);
  EXPECT_EQ(r.collision_checks, r.iterations);
  // Every input gets drawn: the added vertices use (nearly) all 58 of them.
  std::set<int> inputs(sst.tree().input.begin() + 1, sst.tree().input.end());
  EXPECT_GE(inputs.size(), 50u);
}

// random_input on task 5, where one random input of 0.5 s moves the bicycle far enough: measured
// 100 of 100 seeds (1..100) at these radii, so below 17 of 20 has probability < 0.001 for any
// success rate >= 0.97 (the 95% lower bound from 100 of 100). On tasks 1-4 random_input almost
// never succeeds in 10,000 iterations (task 1: 0 of 40 seeds, also at 3x the goal tolerance, and
// 0 of 10 at 30,000 iterations; docs/SST.md), so task 1 is no place for a success-rate test.
TEST(Sst, RandomInputSucceedsOnTask5) {
  const Scenario s = load_or_die("scenarios/task5.json");
  const ScenarioSetup setup = build_setup(s);
  Sst sst(setup.problem(s), SstParams{.selection_radius = 0.08, .pruning_radius = 0.04,
                                      .extension = SstExtension::kRandomInput});
  auto sampler = uniform_sampler(s);
  int successes = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    successes += sst.plan(s.start, *sampler, rng).success;
  }
  EXPECT_GE(successes, 17);
}

// ---------------------------------------------------------------------------------------------
// The scenario section.

std::string task1_text() {
  std::ifstream in(source_path("scenarios/task1.json"));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string task1_with_sst(const Json& section) {
  Json j = Json::parse(task1_text());
  j["planner"]["sst"] = section;
  return j.dump(2);
}

Diagnostics load_diagnostics(const std::string& text) {
  return load_scenario_text(text, "task1-modified.json").diagnostics;
}

::testing::AssertionResult has_diagnostic(const Diagnostics& ds, const std::string& pointer,
                                          const std::string& words) {
  std::string all;
  for (const auto& d : ds) {
    if (d.pointer == pointer && d.message.find(words) != std::string::npos)
      return ::testing::AssertionSuccess();
    all += "\n  " + d.str();
  }
  return ::testing::AssertionFailure() << "no \"" << words << "\" at " << pointer << " in:" << all;
}

TEST(SstSection, ValidSectionLoadsAndBuilds) {
  const Json section = {{"selection_radius", 0.02}, {"pruning_radius", 0.01},
                        {"extension", "random_input"}};
  const ScenarioLoad load = load_scenario_text(task1_with_sst(section), "t.json");
  ASSERT_TRUE(load.scenario) << (load.diagnostics.empty() ? "" : load.diagnostics[0].str());
  const Scenario& s = *load.scenario;
  ASSERT_TRUE(s.planner.sections.count("sst"));
  const PlannerSpec& spec = planner_spec("sst");
  EXPECT_EQ(spec.success_rule, kAnyVertexRule);
  EXPECT_TRUE(spec.needs_section);
  const ScenarioSetup setup = build_setup(s);
  const auto planner = spec.build(setup.problem(s), &s.planner.sections.at("sst"));
  const auto* sst = dynamic_cast<const Sst*>(planner.get());
  ASSERT_NE(sst, nullptr);
  EXPECT_EQ(sst->params().selection_radius, 0.02);
  EXPECT_EQ(sst->params().pruning_radius, 0.01);
  EXPECT_EQ(sst->params().extension, SstExtension::kRandomInput);
  EXPECT_THROW(spec.build(setup.problem(s), nullptr), std::invalid_argument);
  // extension defaults to select_input
  const ScenarioLoad plain = load_scenario_text(
      task1_with_sst({{"selection_radius", 0.02}, {"pruning_radius", 0.01}}), "t.json");
  ASSERT_TRUE(plain.scenario);
  const auto p2 = spec.build(setup.problem(s), &plain.scenario->planner.sections.at("sst"));
  EXPECT_EQ(dynamic_cast<const Sst&>(*p2).params().extension, SstExtension::kSelectInput);
}

TEST(SstSection, TheCommittedScenariosCarryTheScannedRadii) {
  // docs/SST.md: the radius scan's choice per task (delta_BN = 2 delta_s).
  const std::map<int, double> pruning = {{1, 0.00025}, {2, 0.002}, {3, 0.00025}, {4, 0.004},
                                         {5, 0.02}};
  for (const auto& [task, delta_s] : pruning) {
    const Scenario s = load_or_die("scenarios/task" + std::to_string(task) + ".json");
    ASSERT_TRUE(s.planner.sections.count("sst")) << "task " << task;
    const ScenarioSetup setup = build_setup(s);
    const auto planner = planner_spec("sst").build(setup.problem(s), &s.planner.sections.at("sst"));
    const SstParams& params = dynamic_cast<const Sst&>(*planner).params();
    EXPECT_EQ(params.pruning_radius, delta_s) << "task " << task;
    EXPECT_EQ(params.selection_radius, 2 * delta_s) << "task " << task;
    EXPECT_EQ(params.extension, SstExtension::kSelectInput) << "task " << task;
  }
}

TEST(SstSection, EveryProblemIsReportedAtItsPointer) {
  const Json good = {{"selection_radius", 0.02}, {"pruning_radius", 0.01}};
  auto with = [&](const std::string& key, const Json& value) {
    Json j = good;
    j[key] = value;
    return task1_with_sst(j);
  };
  auto without = [&](const std::string& key) {
    Json j = good;
    j.erase(key);
    return task1_with_sst(j);
  };
  EXPECT_TRUE(has_diagnostic(load_diagnostics(without("pruning_radius")), "/planner/sst",
                             "missing key \"pruning_radius\""));
  EXPECT_TRUE(has_diagnostic(load_diagnostics(without("selection_radius")), "/planner/sst",
                             "missing key \"selection_radius\""));
  EXPECT_TRUE(has_diagnostic(load_diagnostics(with("pruning_radius", -0.01)),
                             "/planner/sst/pruning_radius", "must be > 0"));
  EXPECT_TRUE(has_diagnostic(load_diagnostics(with("selection_radius", 0)),
                             "/planner/sst/selection_radius", "must be > 0"));
  EXPECT_TRUE(has_diagnostic(load_diagnostics(with("pruning_radius", "0.01")),
                             "/planner/sst/pruning_radius", "expected a number"));
  EXPECT_TRUE(has_diagnostic(load_diagnostics(with("extension", "steer_towards")),
                             "/planner/sst/extension", "unknown extension \"steer_towards\""));
  EXPECT_TRUE(has_diagnostic(load_diagnostics(with("extension", 1)), "/planner/sst/extension",
                             "expected a string"));
  EXPECT_TRUE(has_diagnostic(load_diagnostics(with("delta_s", 0.01)), "/planner/sst/delta_s",
                             "unknown key"));
  EXPECT_TRUE(has_diagnostic(load_diagnostics(task1_with_sst(0.01)), "/planner/sst",
                             "expected an object"));
  // JSON has no NaN: nlohmann writes it as null. A number beyond double range fails the parse,
  // reported at its member.
  EXPECT_TRUE(has_diagnostic(load_diagnostics(with("pruning_radius", NAN)),
                             "/planner/sst/pruning_radius", "expected a number, found null"));
  std::string huge = task1_with_sst(good);
  const std::string member = "\"pruning_radius\": 0.01";
  ASSERT_NE(huge.find(member), std::string::npos);
  huge.replace(huge.find(member), member.size(), "\"pruning_radius\": 1e400");
  EXPECT_TRUE(has_diagnostic(load_diagnostics(huge), "/planner/sst/pruning_radius", "finite"));
  // The section's own check sees NaN and infinity when handed them as values.
  for (double bad : {std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    Diagnostics out;
    Json j = good;
    j["selection_radius"] = bad;
    planner_spec("sst").check_section(JsonContext("f", out), j, "/planner/sst", testing::task1_space());
    EXPECT_TRUE(has_diagnostic(out, "/planner/sst/selection_radius", "not finite"));
  }
  // Several problems at once are all reported.
  Json many = {{"selection_radius", -1}, {"extension", "x"}, {"radius", 1}};
  const Diagnostics ds = load_diagnostics(task1_with_sst(many));
  EXPECT_TRUE(has_diagnostic(ds, "/planner/sst/selection_radius", "must be > 0"));
  EXPECT_TRUE(has_diagnostic(ds, "/planner/sst", "missing key \"pruning_radius\""));
  EXPECT_TRUE(has_diagnostic(ds, "/planner/sst/extension", "unknown extension"));
  EXPECT_TRUE(has_diagnostic(ds, "/planner/sst/radius", "unknown key"));
}

TEST(SstSection, ConstructorRejectsBadRadii) {
  const Scenario s = load_or_die("scenarios/task1.json");
  const ScenarioSetup setup = build_setup(s);
  for (double bad : {0.0, -0.01, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(Sst(setup.problem(s), SstParams{.selection_radius = bad, .pruning_radius = 0.01}),
                 std::invalid_argument);
    EXPECT_THROW(Sst(setup.problem(s), SstParams{.selection_radius = 0.02, .pruning_radius = bad}),
                 std::invalid_argument);
  }
}

}  // namespace
}  // namespace rrtbench
