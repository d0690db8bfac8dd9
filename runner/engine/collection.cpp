#include "runner/engine/collection.h"

#include <limits>
#include <memory>

#include "core/collect.h"
#include "core/learning/learner_registry.h"
#include "core/planning/rrt.h"
#include "core/samplers/uniform_sampler.h"
#include "core/seeding.h"
#include "core/stats.h"

namespace rrtbench::cli {

struct CollectionRuns::Work {
  const Scenario& scenario;
  std::uint64_t base;
  std::string variant;
  ScenarioSetup setup;
  std::vector<State> starts;
  int tests = 0;
  struct Outcome {
    std::uint64_t seed = 0;
    PlanOutcome result;
    int tree_vertices = 0;
    std::vector<State> x_path;
  };
  std::vector<Outcome> outcomes;
  // Algorithm 1 as the paper runs it: MSL's RRT with U-PDF, whichever planners the learned
  // distribution is later used with. One planner per worker, reused across its runs.
  std::vector<std::unique_ptr<Rrt>> planners;
};

CollectionRuns::CollectionRuns(const Scenario& scenario, std::uint64_t base, int jobs, std::string variant)
    : work_(new Work{scenario, base, std::move(variant), build_setup(scenario), {}, scenario.collection.tests, {}, {}}) {
  work_->starts = construction_starts(scenario, work_->setup);
  // <= CollectionConfig::kMaxRuns (validated)
  work_->outcomes.resize(work_->starts.size() * static_cast<std::size_t>(work_->tests));
  work_->planners.resize(static_cast<std::size_t>(jobs));
}

CollectionRuns::~CollectionRuns() = default;

int CollectionRuns::runs() const { return static_cast<int>(work_->outcomes.size()); }

void CollectionRuns::run(int index, int worker) {
  Work& s = *work_;
  std::unique_ptr<Rrt>& planner = s.planners[static_cast<std::size_t>(worker)];
  if (!planner) {
    // Algorithm 1 has no time limit: its S must be the same on every machine, and every shard
    // of a plan collects it again and must agree (rrtbench table checks that they do).
    Problem unlimited = s.setup.problem(s.scenario);
    unlimited.time_limit_s = std::numeric_limits<double>::infinity();
    planner = std::make_unique<Rrt>(unlimited);
  }
  const int query = index / s.tests, test = index % s.tests;
  Work::Outcome& o = s.outcomes[static_cast<std::size_t>(index)];
  o.seed = run_seed(s.base, RunIdentity{.task = s.scenario.name,
                                        .variant = s.variant,
                                        .sampler = "collect",
                                        .query = static_cast<std::uint64_t>(query),
                                        .trial = static_cast<std::uint64_t>(test)});
  UniformSampler uniform(s.scenario.space);
  Rng rng(o.seed);
  o.result = planner->plan(s.starts[static_cast<std::size_t>(query)], uniform, rng);
  o.tree_vertices = planner->tree().live_vertices();
  o.x_path = path_samples(planner->tree(), o.result);
}

CollectionOutcome CollectionRuns::finish() const {
  const Work& s = *work_;
  const Scenario& scenario = s.scenario;
  const int tests = s.tests, runs = this->runs();
  std::vector<State> samples;
  int successes = 0;
  OrderedJson run_list = OrderedJson::array();
  for (int index = 0; index < runs; ++index) {
    const Work::Outcome& o = s.outcomes[static_cast<std::size_t>(index)];
    successes += o.result.success;
    samples.insert(samples.end(), o.x_path.begin(), o.x_path.end());
    OrderedJson r;
    r["query"] = index / tests;
    r["test"] = index % tests;
    r["seed"] = o.seed;
    r["start"] = state_to_json(scenario.space, s.starts[static_cast<std::size_t>(index / tests)]);
    r["success"] = o.result.success;
    r["iterations"] = o.result.iterations;
    r["tree_vertices"] = o.tree_vertices;
    r["path_vertices"] = o.result.path.size();
    r["samples_collected"] = o.x_path.size();
    run_list.push_back(r);
  }
  const std::string shape = std::to_string(s.starts.size()) + " construction queries x " +
                            std::to_string(tests) + " tests";
  if (samples.empty())
    throw std::runtime_error(scenario.name + (s.variant == kBaseVariant ? "" : " variant " + s.variant) +
                             ": S is empty: none of the " + std::to_string(runs) +
                             " U-PDF construction runs (" + shape + ") succeeded");

  const Interval rate = wilson_interval(successes, runs);
  OrderedJson info;
  info["base_seed"] = s.base;
  if (s.variant != kBaseVariant) info["variant"] = s.variant;
  info["construction_queries"] = s.starts.size();
  info["tests"] = tests;
  info["runs"] = runs;
  info["successes"] = successes;
  info["success_rate"] = rate.estimate;
  info["success_wilson95"] = {rate.lower, rate.upper};
  info["success_rule"] = kMslNearestVertexRule;
  info["run_list"] = run_list;
  Distribution dist = make_distribution(scenario.name, scenario.content_hash, scenario.space,
                                              samples, scenario.collection.bins,
                                              scenario.collection.joint_bins);
  fit_learners(dist, scenario.space, builtin_learners());

  return CollectionOutcome{std::move(dist), std::move(info), runs, successes, shape};
}

}  // namespace rrtbench::cli
