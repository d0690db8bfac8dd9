// What one RRT iteration costs, and where it goes, on trees the planner grew (Google Benchmark;
// scripts/bench_table.py turns these into `make bench`'s table).
//
// For task T and N vertices the tree is the first N vertices of bench::grown_tree(T, N), frozen:
// each timed iteration is the body of Rrt::plan's loop (goal test, sample through the Sampler
// interface, nearest vertex, Rrt::select_input over every input, goal-distance update) without
// inserting the new vertex, so every iteration meets a tree of exactly N vertices.
//
// The split times the parts alone on recorded work: the same U-PDF stream (Rng 12345) is
// replayed outside timing against the frozen tree, recording per iteration x_rand, x_near and
// every candidate state_valid is called on. BM_IterNearest times the k-d tree queries of those
// x_rand (BM_IterNearestLinear the linear scan, MSL's SelectNode), BM_IterPropagate
// propagate_all from those x_near, BM_IterCollision the state_valid calls of each iteration.
// What BM_Iteration costs beyond the three is the rest: the draw, the candidates' distances
// and their scan, the goal test.
//
// BM_WholeRun is Rrt::plan over the scenario's whole 10,000-iteration budget (no run succeeds),
// the planner's buffers reused as in a batch.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bench_tasks.h"
#include "core/nearest.h"
#include "core/nearest_kdtree.h"
#include "core/planning/rrt.h"
#include "core/planning/select_input.h"
#include "core/samplers/uniform_sampler.h"

namespace rrtbench {
namespace {

constexpr int kRecorded = 4096;  // iterations of recorded work, cycled (a power of two)
constexpr std::uint64_t kDrawSeed = 12345;

struct Workload {
  std::unique_ptr<NearestKdTree> index;
  std::unique_ptr<LinearNearest> linear;
  std::vector<State> x_rand, x_near;
  std::vector<int> first_check;  // iteration i checked checked[first_check[i] .. first_check[i + 1])
  std::vector<State> checked;
  int goal_vertex = 0;
  std::string error;  // non-empty when the tree could not be grown or the index disagrees
};

const Workload& workload(int task, int n) {
  static std::map<std::pair<int, int>, std::unique_ptr<Workload>> cache;
  std::unique_ptr<Workload>& w = cache[{task, n}];
  if (w) return *w;
  w = std::make_unique<Workload>();
  const bench::BenchTask& t = bench::bench_task(task);
  const std::vector<State>& v = bench::grown_tree(task, n);
  if (!t.error.empty() || static_cast<int>(v.size()) < n) {
    w->error = "task " + std::to_string(task) + ": could not grow a tree of " + std::to_string(n) + " vertices";
    return *w;
  }
  const Problem& p = t.problem;
  w->index = std::make_unique<NearestKdTree>(*p.metric, n);
  w->linear = std::make_unique<LinearNearest>(*p.metric, n);
  double best = INFINITY;
  for (int i = 0; i < n; ++i) {
    w->index->insert(v[i]);
    w->linear->insert(v[i]);
    const double d = (*p.metric)(v[i], p.goal);
    if (d < best) {
      best = d;
      w->goal_vertex = i;
    }
  }
  UniformSampler sampler(t.scenario.space);
  Rng rng(kDrawSeed);
  std::vector<State> candidates(static_cast<std::size_t>(p.model->input_count()));
  for (int k = 0; k < kRecorded; ++k) {
    const State x_rand = sampler.sample(rng);
    const int near = w->index->nearest(x_rand);
    if (near != w->linear->nearest(x_rand)) {
      w->error = "task " + std::to_string(task) + ": the k-d tree and the linear scan disagree";
      return *w;
    }
    w->x_rand.push_back(x_rand);
    w->x_near.push_back(v[near]);
    w->first_check.push_back(static_cast<int>(w->checked.size()));
    // select_input's scan, recording what it checks.
    p.model->propagate_all(v[near], candidates);
    double d_min = (*p.metric)(v[near], x_rand);
    for (const State& x : candidates) {
      const double d = (*p.metric)(x, x_rand);
      if (d < d_min && x != v[near]) {
        w->checked.push_back(x);
        if (state_valid(p, x)) d_min = d;
      }
    }
  }
  w->first_check.push_back(static_cast<int>(w->checked.size()));
  return *w;
}

const Workload* usable(benchmark::State& state) {
  const Workload& w = workload(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  if (!w.error.empty()) {
    state.SkipWithError(w.error.c_str());
    return nullptr;
  }
  return &w;
}

void BM_Iteration(benchmark::State& state) {
  const Workload* w = usable(state);
  if (w == nullptr) return;
  const bench::BenchTask& t = bench::bench_task(static_cast<int>(state.range(0)));
  const Problem& p = t.problem;
  const std::vector<State>& v = bench::grown_tree(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  Rrt rrt(p);  // only its select_input (and its candidate buffer) is used
  UniformSampler uniform(t.scenario.space);
  Sampler& sampler = uniform;  // called through the interface, as Rrt::plan does
  Rng rng(kDrawSeed);
  std::int64_t checks = 0;
  double goal_distance = (*p.metric)(v[w->goal_vertex], p.goal);
  for (auto _ : state) {
    const bool done = within_tolerance(*p.space, v[w->goal_vertex], p.goal, p.goal_tolerance);
    benchmark::DoNotOptimize(done);
    const State x_rand = sampler.sample(rng);
    const int near = w->index->nearest(x_rand);
    State x_new;
    if (rrt.select_input(v[near], x_rand, &x_new, &checks) >= 0) {
      const double d = (*p.metric)(x_new, p.goal);
      if (d < goal_distance) goal_distance = d;
      benchmark::DoNotOptimize(x_new);
    }
  }
  benchmark::DoNotOptimize(goal_distance);
  state.counters["checks/iter"] = static_cast<double>(checks) / static_cast<double>(state.iterations());
}

template <class Index>
void time_nearest(benchmark::State& state, const Workload& w, const Index& index) {
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(index.nearest(w.x_rand[i]));
    i = (i + 1) & (kRecorded - 1);
  }
}

void BM_IterNearest(benchmark::State& state) {
  if (const Workload* w = usable(state)) time_nearest(state, *w, *w->index);
}

void BM_IterNearestLinear(benchmark::State& state) {
  if (const Workload* w = usable(state)) time_nearest(state, *w, *w->linear);
}

void BM_IterPropagate(benchmark::State& state) {
  const Workload* w = usable(state);
  if (w == nullptr) return;
  const Model& model = *bench::bench_task(static_cast<int>(state.range(0))).problem.model;
  std::vector<State> out(static_cast<std::size_t>(model.input_count()));
  std::size_t i = 0;
  for (auto _ : state) {
    model.propagate_all(w->x_near[i], out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = (i + 1) & (kRecorded - 1);
  }
}

void BM_IterCollision(benchmark::State& state) {
  const Workload* w = usable(state);
  if (w == nullptr) return;
  const Problem& p = bench::bench_task(static_cast<int>(state.range(0))).problem;
  std::size_t i = 0;
  for (auto _ : state) {
    for (int c = w->first_check[i]; c < w->first_check[i + 1]; ++c)
      benchmark::DoNotOptimize(state_valid(p, w->checked[static_cast<std::size_t>(c)]));
    i = (i + 1) & (kRecorded - 1);
  }
  state.counters["checks/iter"] = static_cast<double>(w->checked.size()) / kRecorded;
}

// Tasks 1 and 4 (kinematic car) at 1k, 10k and 100k vertices; task 5's dynamic bicycle adds a
// vertex ever more rarely (about 3,900 after 400,000 iterations), so it stops at 3k.
void sizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"task", "vertices"});
  for (int task : {1, 4})
    for (int n : {1000, 10000, 100000}) b->Args({task, n});
  for (int n : {1000, 3000}) b->Args({5, n});
}
BENCHMARK(BM_Iteration)->Apply(sizes);
BENCHMARK(BM_IterNearest)->Apply(sizes);
BENCHMARK(BM_IterNearestLinear)->Apply(sizes);
BENCHMARK(BM_IterPropagate)->Apply(sizes);
BENCHMARK(BM_IterCollision)->Apply(sizes);

void BM_WholeRun(benchmark::State& state) {
  const bench::BenchTask& t = bench::bench_task(static_cast<int>(state.range(0)));
  if (!t.error.empty()) {
    state.SkipWithError(t.error.c_str());
    return;
  }
  Rrt rrt(t.problem);
  UniformSampler sampler(t.scenario.space);
  std::int64_t iterations = 0, vertices = 0;
  for (auto _ : state) {
    Rng rng(1);
    const PlanOutcome r = rrt.plan(t.problem.start, sampler, rng);
    if (r.success || r.iterations != t.problem.max_iterations) {
      state.SkipWithError("run stopped before the iteration budget");
      return;
    }
    iterations += r.iterations;
    vertices += rrt.tree().size();
  }
  state.counters["iter/s"] = benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kIsRate);
  state.counters["vertices"] = static_cast<double>(vertices) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_WholeRun)->ArgName("task")->DenseRange(1, bench::kMaxTask)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rrtbench
