// World::footprint_free (exact pre-test, Box2D only near contact) beside footprint_free_box2d
// (the reference path: bounding circles, then b2TestOverlap for every obstacle they do not
// reject) on the same poses in one run, so their ratio is measured under the same conditions.
//
// Poses are those the planner really checks: a tree is grown by Rrt::plan (U-PDF sampler,
// seed 1, goal tolerance 1e-9 so no run stops early), then MSL's SelectInput is replayed
// outside timing on 4096 uniform samples against it, recording every candidate end state that
// beats the best and lies inside the state bounds, i.e. every call state_valid makes to
// footprint_free. Task 1 has one obstacle, task 4 four walls with narrow passages.
// BM_WorldRandom uses uniform states instead. The set-up checks that both paths agree on
// every pose (the smoke test fails otherwise).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench_tasks.h"
#include "core/nearest_kdtree.h"
#include "core/planning/rrt.h"
#include "core/random.h"
#include "core/samplers/uniform_sampler.h"
#include "core/scenario.h"
#include "core/world.h"

namespace rrtbench {
namespace {

constexpr int kSelects = 4096;  // replayed SelectInput calls
constexpr int kRandomPoses = 1 << 16;

struct Poses {
  std::string error;                // non-empty when the set-up failed
  const ScenarioSetup* setup = nullptr;
  std::vector<State> checked;       // what footprint_free sees in the planner, in order
  std::vector<State> random;        // uniform over the state space
};

std::unique_ptr<Poses> make_poses(int task) {
  auto out = std::make_unique<Poses>();
  const bench::BenchTask& t = bench::bench_task(task);
  if (!t.error.empty()) {
    out->error = t.error;
    return out;
  }
  out->setup = &t.setup;
  const Problem& p = t.problem;
  const std::vector<State>& vertices = bench::grown_tree(task, 1);  // the 10,000-iteration tree
  UniformSampler sampler(t.scenario.space);
  NearestKdTree index(t.setup.metric, static_cast<int>(vertices.size()));
  for (const State& v : vertices) index.insert(v);

  Rng replay_rng(999);
  std::vector<State> cand(static_cast<std::size_t>(p.model->input_count()));
  for (int k = 0; k < kSelects; ++k) {  // mirrors select_input (core/planning/select_input.cpp)
    const State x_rand = sampler.sample(replay_rng);
    const State& x_near = vertices[static_cast<std::size_t>(index.nearest(x_rand))];
    p.model->propagate_all(x_near, cand);
    double d_min = (*p.metric)(x_near, x_rand);
    for (const State& x : cand) {
      const double d = (*p.metric)(x, x_rand);
      if (d < d_min && x != x_near && p.space->contains(x)) {
        out->checked.push_back(x);
        if (p.world->footprint_free(x[0], x[1], x[2])) d_min = d;
      }
    }
  }
  Rng random_rng(4242);
  for (int k = 0; k < kRandomPoses; ++k) out->random.push_back(sampler.sample(random_rng));

  const World& w = *out->setup->world;
  for (const auto* poses : {&out->checked, &out->random})
    for (const State& s : *poses)
      if (w.footprint_free(s[0], s[1], s[2]) != w.footprint_free_box2d(s[0], s[1], s[2]))
        out->error = "footprint_free and footprint_free_box2d disagree";
  return out;
}

const Poses& poses(int task) {
  static std::map<int, std::unique_ptr<Poses>> cache;
  auto& p = cache[task];
  if (!p) p = make_poses(task);
  return *p;
}

// range(0): task; range(1): 1 = footprint_free, 0 = footprint_free_box2d.
void run(benchmark::State& state, bool checked) {
  const Poses& p = poses(static_cast<int>(state.range(0)));
  if (!p.error.empty()) {
    state.SkipWithError(p.error.c_str());
    return;
  }
  const std::vector<State>& v = checked ? p.checked : p.random;
  const World& w = *p.setup->world;
  const bool fast = state.range(1) != 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const State& s = v[i];
    const bool free = fast ? w.footprint_free(s[0], s[1], s[2]) : w.footprint_free_box2d(s[0], s[1], s[2]);
    benchmark::DoNotOptimize(free);
    if (++i == v.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(fast ? "footprint_free" : "box2d reference");
  std::int64_t free_count = 0;  // over the whole pool, the same for both paths
  for (const State& s : v) free_count += w.footprint_free(s[0], s[1], s[2]);
  state.counters["free_frac"] = static_cast<double>(free_count) / static_cast<double>(v.size());
  state.counters["poses"] = static_cast<double>(v.size());
}

void BM_WorldChecked(benchmark::State& state) { run(state, /*checked=*/true); }
void BM_WorldRandom(benchmark::State& state) { run(state, /*checked=*/false); }
BENCHMARK(BM_WorldChecked)->ArgNames({"task", "pretest"})->Args({1, 1})->Args({1, 0})->Args({4, 1})->Args({4, 0});
BENCHMARK(BM_WorldRandom)->ArgNames({"task", "pretest"})->Args({1, 1})->Args({1, 0})->Args({4, 1})->Args({4, 0});

}  // namespace
}  // namespace rrtbench
