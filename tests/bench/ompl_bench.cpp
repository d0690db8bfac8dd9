// rrtbench's planner and OMPL's control::RRT on the same work (Google Benchmark; built with
// OMPL only). Every task is loaded as bench_tasks.h says (goal tolerance 1e-9), so no run
// succeeds and both planners spend the whole 10,000-iteration budget; both draw x_rand from the
// same U-PDF sampler and Rng seed, so they grow the same tree (checked: the run is refused
// otherwise) and the ratio of their iter/s is the ratio of their costs for identical work.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/util/Console.h>

#include "bench_tasks.h"
#include "core/nearest_kdtree.h"
#include "core/planning/rrt.h"
#include "core/samplers/uniform_sampler.h"
#include "core/scenario.h"
#include "ompl_bridge/ompl_planner.h"
#include "ompl_bridge/space_information.h"
#include "ompl_bridge/state_space.h"

namespace rrtbench {
namespace {

using bench::BenchTask;
const BenchTask& task(int n) { return bench::bench_task(n); }

struct RrtbenchPlanner {
  explicit RrtbenchPlanner(const BenchTask& t) : rrt(t.problem) {}
  PlanOutcome plan(Sampler& s, Rng& r) { return rrt.plan(rrt.problem().start, s, r); }
  Rrt rrt;
};

struct OmplPlannerSameDraws {
  explicit OmplPlannerSameDraws(const BenchTask& t)
      : planner(t.problem, {.step_s = t.scenario.model.step.step_s,
                            .rule = omplbridge::SuccessRule::kMslNearestVertex}) {}
  PlanOutcome plan(Sampler& s, Rng& r) { return planner.plan(s, r); }
  omplbridge::OmplPlanner planner;
};

// The tree both planners grow from seed 1, summarised, so each run can be checked against it.
struct Reference {
  PlanOutcome outcome;
  int tree_vertices = 0;
};
Reference reference_run(const BenchTask& t) {
  Rrt rrt(t.problem);
  UniformSampler sampler(t.scenario.space);
  Rng rng(1);
  Reference r{rrt.plan(t.problem.start, sampler, rng), 0};
  r.tree_vertices = rrt.tree().size();
  return r;
}

template <class Planner>
void BM_FullRun(benchmark::State& state) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const BenchTask& t = task(static_cast<int>(state.range(0)));
  if (!t.error.empty()) {
    state.SkipWithError(t.error.c_str());
    return;
  }
  const Reference reference = reference_run(t);
  Planner planner(t);
  UniformSampler sampler(t.scenario.space);
  std::int64_t iterations = 0;
  for (auto _ : state) {
    Rng rng(1);
    const PlanOutcome r = planner.plan(sampler, rng);
    if (r.iterations != reference.outcome.iterations || r.goal_vertex != reference.outcome.goal_vertex ||
        r.collision_checks != reference.outcome.collision_checks) {
      state.SkipWithError("the planner did not grow rrtbench's tree");
      break;
    }
    iterations += r.iterations;
  }
  state.counters["iter/s"] = benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kIsRate);
  state.counters["vertices"] = reference.tree_vertices;
}
BENCHMARK_TEMPLATE(BM_FullRun, RrtbenchPlanner)->DenseRange(1, 5)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_FullRun, OmplPlannerSameDraws)->DenseRange(1, 5)->Unit(benchmark::kMillisecond);

// Nearest vertex alone on task 1's planner-grown trees of 1k, 10k and 100k vertices, U-PDF
// queries: rrtbench's k-d tree against OMPL's default structure for a metric space (GNAT) with
// the same metric, in one process.
struct NearestCase {
  std::vector<State> vertices;
  std::vector<State> queries;
};

const NearestCase& nearest_case(int n) {
  static std::map<int, NearestCase> cases;
  NearestCase& c = cases[n];
  if (c.queries.empty()) {
    const std::vector<State>& v = bench::grown_tree(1, n);
    if (static_cast<int>(v.size()) >= n) c.vertices.assign(v.begin(), v.begin() + n);
    UniformSampler sampler(task(1).scenario.space);
    Rng q(777);
    for (int i = 0; i < 4096; ++i) c.queries.push_back(sampler.sample(q));
  }
  return c;
}

void BM_Nearest_KdTree(benchmark::State& state) {
  const NearestCase& c = nearest_case(static_cast<int>(state.range(0)));
  if (c.vertices.empty()) {
    state.SkipWithError("could not grow the task-1 tree");
    return;
  }
  NearestKdTree kd(task(1).setup.metric, static_cast<int>(c.vertices.size()));
  for (const State& v : c.vertices) kd.insert(v);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kd.nearest(c.queries[i]));
    i = (i + 1) % c.queries.size();
  }
}
BENCHMARK(BM_Nearest_KdTree)->ArgName("vertices")->Arg(1000)->Arg(10000)->Arg(100000);

void BM_Nearest_OmplGnat(benchmark::State& state) {
  namespace ob = ompl::base;
  const NearestCase& c = nearest_case(static_cast<int>(state.range(0)));
  if (c.vertices.empty()) {
    state.SkipWithError("could not grow the task-1 tree");
    return;
  }
  const BenchTask& t = task(1);
  auto si = omplbridge::make_space_information(t.problem, t.scenario.model.step.step_s);
  const int dim = t.scenario.space.dim;
  std::vector<ob::State*> stored, queries;
  for (const State& v : c.vertices) {
    stored.push_back(si->allocState());
    omplbridge::from_state(v, stored.back(), dim);
  }
  for (const State& q : c.queries) {
    queries.push_back(si->allocState());
    omplbridge::from_state(q, queries.back(), dim);
  }
  ompl::NearestNeighborsGNATNoThreadSafety<ob::State*> gnat;
  gnat.setDistanceFunction([&si](ob::State* const& a, ob::State* const& b) { return si->distance(a, b); });
  for (ob::State* s : stored) gnat.add(s);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gnat.nearest(queries[i]));
    i = (i + 1) % queries.size();
  }
  for (ob::State* s : stored) si->freeState(s);
  for (ob::State* s : queries) si->freeState(s);
}
BENCHMARK(BM_Nearest_OmplGnat)->ArgName("vertices")->Arg(1000)->Arg(10000)->Arg(100000);

}  // namespace
}  // namespace rrtbench
