// Micro-benchmarks of the task-1 planner's parts (Google Benchmark; iteration_bench.cpp times
// whole iterations and runs on tasks 1, 4 and 5).
//
// Everything is loaded from scenarios/task1.json through load_scenario_file + build_setup. The
// goal tolerance is set to 1e-9 on every coordinate before building, so no run ever succeeds
// and trees grow to the iteration budget. All trees here are grown with the U-PDF sampler.
//
// Trees "of N vertices" are prefixes of one tree grown by the real planner (Rrt::plan, seed 1):
// the planner only appends, so the first N vertices are exactly the tree it had when it reached
// N vertices. Nearest-vertex indexes get the capacity the planner gives its own on task 1
// (max_iterations + 1 = 10001).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench_tasks.h"
#include "core/metric.h"
#include "core/models/kinematic_car.h"
#include "core/nearest_kdtree.h"
#include "core/random.h"
#include "core/planning/rrt.h"
#include "core/samplers/uniform_sampler.h"
#include "core/scenario.h"
#include "core/planning/tree.h"
#include "core/world.h"

namespace rrtbench {
namespace {

constexpr int kPoolSize = 4096;  // pre-drawn queries / poses / states, cycled (power of two)
constexpr int kMaxTreeN = 10000;

// Task 1 as bench_tasks.h loads it (goal tolerance 1e-9).
const bench::BenchTask& task1() { return bench::bench_task(1); }

// Returns false (and marks the benchmark skipped) when task 1 did not load.
bool task1_ok(benchmark::State& state) {
  if (!task1().error.empty()) {
    state.SkipWithError(task1().error.c_str());
    return false;
  }
  return true;
}

// The vertices of a real task-1 tree with at least kMaxTreeN vertices (U-PDF, seed 1).
const std::vector<State>& grown_tree() { return bench::grown_tree(1, kMaxTreeN); }

bool tree_ok(benchmark::State& state, int n) {
  if (!task1_ok(state)) return false;
  if (static_cast<int>(grown_tree().size()) < n) {
    state.SkipWithError("could not grow a task-1 tree with enough vertices");
    return false;
  }
  return true;
}

int planner_capacity() { return task1().problem.max_iterations + 1; }

std::vector<State> uniform_states(std::uint64_t seed) {
  UniformSampler sampler(task1().scenario.space);
  Rng rng(seed);
  std::vector<State> out(kPoolSize);
  for (State& s : out) s = sampler.sample(rng);
  return out;
}

// ---------------------------------------------------------------------------------------------
// 1. One RRT iteration on a tree of N vertices, inserting.
//
// iteration_bench.cpp's BM_Iteration keeps the tree frozen at exactly N vertices (the body of
// Rrt::plan's loop without inserting the new vertex). Insertion is a few push_backs
// (Tree::add) and one k-d tree insert; BM_RrtIterationInsert includes it, letting the tree grow
// by at most 1% before it is reset to the N-prefix with the timer paused, as a cross-check that
// freezing hides nothing (its numbers carry the small PauseTiming overhead).
// ---------------------------------------------------------------------------------------------

struct FrozenTree {
  std::unique_ptr<NearestKdTree> index;
  int goal_vertex = 0;
};

FrozenTree frozen_tree(int n) {
  const bench::BenchTask& t = task1();
  const std::vector<State>& v = grown_tree();
  FrozenTree f;
  f.index = std::make_unique<NearestKdTree>(t.setup.metric, planner_capacity());
  double best = INFINITY;
  for (int i = 0; i < n; ++i) {
    f.index->insert(v[i]);
    const double d = t.setup.metric(v[i], t.problem.goal);
    if (d < best) {
      best = d;
      f.goal_vertex = i;
    }
  }
  return f;
}

void BM_RrtIterationInsert(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  if (!tree_ok(state, n)) return;
  const bench::BenchTask& t = task1();
  const Problem& p = t.problem;
  const Metric& metric = *p.metric;
  const std::vector<State>& v = grown_tree();
  const int drift = std::max(8, n / 100);
  NearestKdTree index(metric, planner_capacity() + drift);
  Tree tree;
  tree.reserve(n + drift);
  int goal_vertex = 0;
  double goal_distance = INFINITY;
  auto reset = [&] {
    index.clear();
    tree.clear();
    goal_distance = INFINITY;
    for (int i = 0; i < n; ++i) {
      index.insert(v[i]);
      tree.add(v[i], i == 0 ? -1 : 0, -1, v[i]);  // parents/inputs/samples are never read here
      const double d = metric(v[i], p.goal);
      if (d < goal_distance) {
        goal_distance = d;
        goal_vertex = i;
      }
    }
  };
  reset();
  Rrt rrt(p);
  UniformSampler uniform(t.scenario.space);
  Sampler& sampler = uniform;
  Rng rng(12345);
  std::int64_t checks = 0;
  for (auto _ : state) {
    const bool done =
        within_tolerance(*p.space, tree.state[goal_vertex], p.goal, p.goal_tolerance);
    benchmark::DoNotOptimize(done);
    const State x_rand = sampler.sample(rng);
    const int near = index.nearest(x_rand);
    State x_new;
    const int input = rrt.select_input(tree.state[near], x_rand, &x_new, &checks);
    if (input < 0) continue;
    const int id = tree.add(x_new, near, input, x_rand);
    index.insert(x_new);
    const double d = metric(x_new, p.goal);
    if (d < goal_distance) {
      goal_distance = d;
      goal_vertex = id;
    }
    if (tree.size() >= n + drift) {
      state.PauseTiming();
      reset();
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["checks/iter"] = static_cast<double>(checks) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_RrtIterationInsert)->Arg(1000)->Arg(10000);

// ---------------------------------------------------------------------------------------------
// 2. Footprint collision test.
// ---------------------------------------------------------------------------------------------

// Whether the footprint's bounding circle at a pose overlaps some obstacle's, computed the way
// World does (centroid = vertex mean, radius = farthest vertex), i.e. whether b2TestOverlap runs.
bool reaches_an_obstacle(const World& w, double x, double y, double theta) {
  const FootprintDef& fp = w.footprint();
  const double hl = fp.length_m / 2.0, hw = fp.width_m / 2.0, off = hl - fp.rear_overhang_m;
  const double cx = x + std::cos(theta) * off, cy = y + std::sin(theta) * off;
  for (const Obstacle& o : w.obstacles()) {
    double ox = 0.0, oy = 0.0, r = 0.0;
    for (const Vec2& v : o.polygon) ox += v.x, oy += v.y;
    ox /= static_cast<double>(o.polygon.size());
    oy /= static_cast<double>(o.polygon.size());
    for (const Vec2& v : o.polygon) r = std::fmax(r, std::hypot(v.x - ox, v.y - oy));
    if (std::hypot(cx - ox, cy - oy) <= std::hypot(hl, hw) + r) return true;
  }
  return false;
}

void run_single_pose(benchmark::State& state, double x, double y, double theta, bool near,
                     bool expect_free) {
  if (!task1_ok(state)) return;
  const World& w = *task1().setup.world;
  if (reaches_an_obstacle(w, x, y, theta) != near) {
    state.SkipWithError(near ? "pose does not reach the obstacle" : "pose reaches an obstacle");
    return;
  }
  if (w.footprint_free(x, y, theta) != expect_free) {
    state.SkipWithError("pose has unexpected collision status");
    return;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(y);
    benchmark::DoNotOptimize(theta);
    const bool free = w.footprint_free(x, y, theta);
    benchmark::DoNotOptimize(free);
  }
  state.SetItemsProcessed(state.iterations());
}

// Open space above the lane, far from the box: bounds test + bounding-circle reject only.
void BM_FootprintFree_Far(benchmark::State& state) {
  run_single_pose(state, 0.3, 0.8, 0.0, /*near=*/false, /*expect_free=*/true);
}
BENCHMARK(BM_FootprintFree_Far);

// In the lane, the front edge 2 cm short of the box (x = 0.62): the bounding circles overlap, so
// b2TestOverlap (GJK) runs, and finds no contact.
void BM_FootprintFree_Near(benchmark::State& state) {
  const FootprintDef& fp = task1().setup.world->footprint();
  const double front = fp.length_m - fp.rear_overhang_m;
  run_single_pose(state, 0.62 - 0.02 - front, 0.3, 0.0, /*near=*/true, /*expect_free=*/true);
}
BENCHMARK(BM_FootprintFree_Near);

void BM_FootprintFree_Random(benchmark::State& state) {
  if (!task1_ok(state)) return;
  static const std::vector<State> poses = uniform_states(4242);
  const World& w = *task1().setup.world;
  std::size_t i = 0;
  std::int64_t free_count = 0;
  for (auto _ : state) {
    const State& s = poses[i];
    const bool free = w.footprint_free(s[0], s[1], s[2]);
    benchmark::DoNotOptimize(free);
    free_count += free;
    i = (i + 1) & (kPoolSize - 1);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["free_frac"] = static_cast<double>(free_count) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_FootprintFree_Random);

// The validity tests (state bounds + footprint) the planner actually runs at 10k vertices:
// SelectInput is replayed outside timing on uniform samples against the frozen 10k tree and
// every candidate it would test is recorded.
struct SelectCase {
  State x_near, x_rand;
};
struct Replay {
  std::vector<State> checked;       // candidate end states passed to state_valid
  std::vector<SelectCase> selects;  // (x_near, x_rand) pairs, one per iteration
};

const Replay& replay_10k() {
  static const Replay r = [] {
    Replay out;
    const bench::BenchTask& t = task1();
    if (!t.error.empty() || static_cast<int>(grown_tree().size()) < kMaxTreeN) return out;
    const Problem& p = t.problem;
    const std::vector<State>& v = grown_tree();
    FrozenTree f = frozen_tree(kMaxTreeN);
    UniformSampler sampler(t.scenario.space);
    Rng rng(999);
    std::vector<State> cand(static_cast<std::size_t>(p.model->input_count()));
    while (out.selects.size() < kPoolSize) {
      const State x_rand = sampler.sample(rng);
      const State& x_near = v[f.index->nearest(x_rand)];
      out.selects.push_back({x_near, x_rand});
      p.model->propagate_all(x_near, cand);
      double d_min = (*p.metric)(x_near, x_rand);
      for (const State& x : cand) {  // mirrors Rrt::select_input
        const double d = (*p.metric)(x, x_rand);
        if (d < d_min && x != x_near) {
          out.checked.push_back(x);
          if (state_valid(p, x)) d_min = d;
        }
      }
    }
    return out;
  }();
  return r;
}

void BM_StateValid_Checked(benchmark::State& state) {
  if (!tree_ok(state, kMaxTreeN)) return;
  const Replay& r = replay_10k();
  if (r.checked.empty()) {
    state.SkipWithError("no checks recorded");
    return;
  }
  const Problem& p = task1().problem;
  std::size_t i = 0;
  std::int64_t valid = 0;
  for (auto _ : state) {
    const bool ok = state_valid(p, r.checked[i]);
    benchmark::DoNotOptimize(ok);
    valid += ok;
    if (++i == r.checked.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["valid_frac"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
  state.counters["checks/select"] =
      static_cast<double>(r.checked.size()) / static_cast<double>(r.selects.size());
}
BENCHMARK(BM_StateValid_Checked);

// Rrt::select_input alone (propagation of 58 inputs, 59 metric evaluations, the validity tests)
// on the (x_near, x_rand) pairs of the 10k-vertex replay.
void BM_SelectInput(benchmark::State& state) {
  if (!tree_ok(state, kMaxTreeN)) return;
  const Replay& r = replay_10k();
  Rrt rrt(task1().problem);
  std::size_t i = 0;
  std::int64_t checks = 0;
  for (auto _ : state) {
    const SelectCase& c = r.selects[i];
    State x_new;
    const int input = rrt.select_input(c.x_near, c.x_rand, &x_new, &checks);
    benchmark::DoNotOptimize(input);
    benchmark::DoNotOptimize(x_new);
    i = (i + 1) & (kPoolSize - 1);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["checks/iter"] = static_cast<double>(checks) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_SelectInput);

// ---------------------------------------------------------------------------------------------
// 3. Propagation of all 58 inputs: the motion table vs direct RK4.
// ---------------------------------------------------------------------------------------------

const std::vector<State>& propagation_starts() {
  // Real tree vertices, so headings and positions vary as in the planner.
  static const std::vector<State> s = [] {
    std::vector<State> out;
    const std::vector<State>& v = grown_tree();
    if (v.empty()) return out;
    for (int i = 0; i < kPoolSize; ++i) out.push_back(v[(static_cast<std::size_t>(i) * 7919) % v.size()]);
    return out;
  }();
  return s;
}

void BM_PropagateAll(benchmark::State& state) {
  if (!tree_ok(state, 1)) return;
  const Model& model = *task1().setup.model;  // through the interface, as the planner calls it
  const std::vector<State>& starts = propagation_starts();
  std::vector<State> out(static_cast<std::size_t>(model.input_count()));
  std::size_t i = 0;
  for (auto _ : state) {
    model.propagate_all(starts[i], out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = (i + 1) & (kPoolSize - 1);
  }
  state.SetItemsProcessed(state.iterations() * model.input_count());  // items = propagations
  state.counters["inputs"] = model.input_count();
}
BENCHMARK(BM_PropagateAll);

void BM_PropagateDirectRk4(benchmark::State& state) {
  if (!tree_ok(state, 1)) return;
  const auto* car = dynamic_cast<const KinematicCar*>(task1().setup.model.get());
  if (car == nullptr) {
    state.SkipWithError("task 1's model is not a KinematicCar");
    return;
  }
  const int m = car->input_count();
  const std::vector<State>& starts = propagation_starts();
  std::vector<State> out(static_cast<std::size_t>(m));
  std::size_t i = 0;
  for (auto _ : state) {
    const State& x = starts[i];
    for (int k = 0; k < m; ++k) out[k] = car->integrate_rk4(x, k);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = (i + 1) & (kPoolSize - 1);
  }
  state.SetItemsProcessed(state.iterations() * m);
  state.counters["inputs"] = m;
}
BENCHMARK(BM_PropagateDirectRk4);

}  // namespace
}  // namespace rrtbench
