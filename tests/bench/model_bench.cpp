// Micro-benchmarks of the models' propagation, the planner's hot path (Google Benchmark).
//
// Task 5 is loaded from scenarios/task5.json through load_scenario_file + build_setup. Its
// states are the vertices of a real task-5 tree: the planner (Rrt::plan, U-PDF, seed 1) with
// a goal tolerance of 1e-9 on every coordinate, so it never succeeds and grows the tree over
// its whole iteration budget (10000 iterations, 565 vertices: most extensions of task 5 fail).
// Every x_near the planner propagates from is such a vertex.
//
// BM_PropagateAll_Task5 times DynamicBicycle::propagate_all (all 58 inputs from one state);
// BM_PropagateEach_Task5 times the per-input reference, propagate(x, i) for every i, on the
// same states in the same order, so one run gives the ratio. Both report one iteration per
// state (all 58 inputs), and their set-up checks that the two agree bit for bit.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <string>
#include <vector>

#include "bench_tasks.h"
#include "core/models/dynamic_bicycle.h"
#include "core/planning/rrt.h"
#include "core/random.h"
#include "core/samplers/uniform_sampler.h"
#include "core/scenario.h"

namespace rrtbench {
namespace {

// Task 5 (bench_tasks.h), with the states of its grown tree.
struct Task5 {
  const Problem* problem = nullptr;
  const DynamicBicycle* model = nullptr;
  std::vector<State> states;  // tree vertices, in insertion order
  std::string error;          // non-empty when loading, growing or checking failed
};

const Task5& task5() {
  static const Task5* t = [] {
    auto* out = new Task5;
    const bench::BenchTask& task = bench::bench_task(5);
    if (!task.error.empty()) {
      out->error = task.error;
      return out;
    }
    out->problem = &task.problem;
    out->model = dynamic_cast<const DynamicBicycle*>(task.setup.model.get());
    if (out->model == nullptr) {
      out->error = "task 5's model is not a DynamicBicycle";
      return out;
    }
    out->states = bench::grown_tree(5, 100);  // the 10,000-iteration tree: 565 vertices
    if (out->states.empty()) {
      out->error = "task 5 did not grow a tree of 100 vertices";
      return out;
    }
    // Every propagate_all output must equal propagate(x, i) exactly.
    const int n = out->model->input_count();
    std::vector<State> all(static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < out->states.size() && out->error.empty(); ++k) {
      out->model->propagate_all(out->states[k], all);
      for (int i = 0; i < n; ++i)
        if (all[static_cast<std::size_t>(i)] != out->model->propagate(out->states[k], i)) {
          out->error = "propagate_all differs from propagate at tree vertex " +
                       std::to_string(k) + ", input " + std::to_string(i);
          break;
        }
    }
    return out;
  }();
  return *t;
}

bool task5_ok(benchmark::State& state) {
  if (!task5().error.empty()) {
    state.SkipWithError(task5().error.c_str());
    return false;
  }
  return true;
}

void BM_PropagateAll_Task5(benchmark::State& state) {
  if (!task5_ok(state)) return;
  const Task5& t = task5();
  const Model& model = *t.problem->model;  // through the interface, as select_input calls it
  std::vector<State> out(static_cast<std::size_t>(model.input_count()));
  std::size_t k = 0;
  for (auto _ : state) {
    model.propagate_all(t.states[k], out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    if (++k == t.states.size()) k = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["inputs"] = model.input_count();
  state.counters["states"] = static_cast<double>(t.states.size());
}
BENCHMARK(BM_PropagateAll_Task5);

// Model::estimate_all, select_input's first step on task 5: x and y estimated, the rest exact.
void BM_EstimateAll_Task5(benchmark::State& state) {
  if (!task5_ok(state)) return;
  const Task5& t = task5();
  const Model& model = *t.problem->model;
  const std::size_t n = static_cast<std::size_t>(model.input_count());
  std::vector<State> out(n);
  std::vector<double> error(n);
  std::vector<double> estimates(n * kPositionEstimateValues);
  std::size_t k = 0;
  for (auto _ : state) {
    model.estimate_all(t.states[k], out, error, estimates);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    if (++k == t.states.size()) k = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EstimateAll_Task5);

// What propagate_all was before it shared work between inputs: propagate(x, i) in input order.
void BM_PropagateEach_Task5(benchmark::State& state) {
  if (!task5_ok(state)) return;
  const Task5& t = task5();
  const DynamicBicycle& model = *t.model;
  const int n = model.input_count();
  std::vector<State> out(static_cast<std::size_t>(n));
  std::size_t k = 0;
  for (auto _ : state) {
    for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = model.propagate(t.states[k], i);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    if (++k == t.states.size()) k = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["inputs"] = n;
}
BENCHMARK(BM_PropagateEach_Task5);

}  // namespace
}  // namespace rrtbench
