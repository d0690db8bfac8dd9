// rrtbench's planner and OMPL's control::RRT on the same work (Google Benchmark; built with
// OMPL only). Every task is loaded with a goal tolerance of 1e-9 on every coordinate, so no run
// succeeds and both planners spend the whole 10,000-iteration budget; both draw x_rand from the
// same U-PDF sampler and Rng seed, so they grow the same tree (checked: the run is refused
// otherwise) and the ratio of their iter/s is the ratio of their costs for identical work.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/util/Console.h>

#include "core/nearest_kdtree.h"
#include "core/planning/rrt.h"
#include "core/samplers/uniform_sampler.h"
#include "core/scenario.h"
#include "ompl_bridge/ompl_planner.h"
#include "ompl_bridge/space_information.h"
#include "ompl_bridge/state_space.h"

namespace rrtbench {
namespace {

// A task, loaded once per task number. Never moved: problem points into scenario and setup.
struct Task {
  Scenario scenario;
  ScenarioSetup setup;
  Problem problem;
  std::string error;
};

const Task& task(int n) {
  static std::unique_ptr<Task> tasks[6];
  if (!tasks[n]) {
    tasks[n] = std::make_unique<Task>();
    Task& t = *tasks[n];
    const std::string path = std::string(RRTBENCH_SOURCE_DIR) + "/scenarios/task" + std::to_string(n) + ".json";
    ScenarioLoad load = load_scenario_file(path);
    if (!load.scenario) {
      t.error = "cannot load " + path;
      return t;
    }
    t.scenario = std::move(*load.scenario);
    for (int i = 0; i < t.scenario.space.dim; ++i) t.scenario.planner.goal_tolerance[i] = 1e-9;
    t.setup = build_setup(t.scenario);
    t.problem = t.setup.problem(t.scenario);
  }
  return *tasks[n];
}

struct RrtbenchPlanner {
  explicit RrtbenchPlanner(const Task& t) : rrt(t.problem) {}
  PlanOutcome plan(Sampler& s, Rng& r) { return rrt.plan(rrt.problem().start, s, r); }
  Rrt rrt;
};

struct OmplPlannerSameDraws {
  explicit OmplPlannerSameDraws(const Task& t)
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
Reference reference_run(const Task& t) {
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
  const Task& t = task(static_cast<int>(state.range(0)));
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

// Nearest vertex alone, over task 1's grown tree (about 7,800 vertices), U-PDF queries: rrtbench's
// k-d tree against OMPL's default structure for a metric space (GNAT) with the same metric.
struct NearestFixture {
  const Task& t = task(1);
  std::vector<State> vertices;
  std::vector<State> queries;
  NearestFixture() {
    Rrt rrt(t.problem);
    UniformSampler sampler(t.scenario.space);
    Rng rng(1);
    (void)rrt.plan(t.problem.start, sampler, rng);
    vertices = rrt.tree().state;
    Rng q(777);
    for (int i = 0; i < 4096; ++i) queries.push_back(sampler.sample(q));
  }
};

const NearestFixture& nearest_fixture() {
  static const NearestFixture f;
  return f;
}

void BM_Nearest_KdTree(benchmark::State& state) {
  const NearestFixture& f = nearest_fixture();
  NearestKdTree kd(f.t.setup.metric, static_cast<int>(f.vertices.size()));
  for (const State& v : f.vertices) kd.insert(v);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kd.nearest(f.queries[i]));
    i = (i + 1) % f.queries.size();
  }
  state.counters["vertices"] = static_cast<double>(f.vertices.size());
}
BENCHMARK(BM_Nearest_KdTree);

void BM_Nearest_OmplGnat(benchmark::State& state) {
  namespace ob = ompl::base;
  const NearestFixture& f = nearest_fixture();
  auto si = omplbridge::make_space_information(f.t.problem, f.t.scenario.model.step.step_s);
  const int dim = f.t.scenario.space.dim;
  std::vector<ob::State*> stored, queries;
  for (const State& v : f.vertices) {
    stored.push_back(si->allocState());
    omplbridge::from_state(v, stored.back(), dim);
  }
  for (const State& q : f.queries) {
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
  state.counters["vertices"] = static_cast<double>(f.vertices.size());
  for (ob::State* s : stored) si->freeState(s);
  for (ob::State* s : queries) si->freeState(s);
}
BENCHMARK(BM_Nearest_OmplGnat);

}  // namespace
}  // namespace rrtbench
