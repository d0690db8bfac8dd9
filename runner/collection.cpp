#include "runner/collection.h"

#include <memory>

#include "core/collect.h"
#include "core/planning/rrt.h"
#include "core/record.h"
#include "core/samplers/uniform_sampler.h"
#include "core/seeding.h"
#include "core/stats.h"
#include "runner/parallel.h"

namespace rrtbench::cli {

CollectionOutcome run_collection(const Scenario& scenario, std::uint64_t base, int jobs) {
  const ScenarioSetup setup = build_setup(scenario);
  const std::vector<State> starts = construction_starts(scenario, setup);
  const int tests = scenario.collection.tests;
  const int runs = static_cast<int>(starts.size()) * tests;  // <= CollectionConfig::kMaxRuns (validated)

  struct Outcome {
    std::uint64_t seed = 0;
    PlanOutcome result;
    int tree_vertices = 0;
    std::vector<State> x_path;
  };
  std::vector<Outcome> outcomes(static_cast<std::size_t>(runs));
  // Algorithm 1 as the paper runs it: MSL's RRT with U-PDF, whichever planners the learned
  // distribution is later used with.
  std::vector<std::unique_ptr<Rrt>> planners(static_cast<std::size_t>(jobs));
  parallel_for(runs, jobs, [&](int index, int worker) {
    if (!planners[worker]) planners[worker] = std::make_unique<Rrt>(setup.problem(scenario));
    const int query = index / tests, test = index % tests;
    Outcome& o = outcomes[index];
    o.seed = run_seed(base, RunIdentity{.task = scenario.name,
                                        .sampler = "collect",
                                        .query = static_cast<std::uint64_t>(query),
                                        .trial = static_cast<std::uint64_t>(test)});
    Rrt& rrt = *planners[worker];
    UniformSampler uniform(scenario.space);
    Rng rng(o.seed);
    o.result = rrt.plan(starts[query], uniform, rng);
    o.tree_vertices = rrt.tree().live_vertices();
    o.x_path = path_samples(rrt.tree(), o.result);
  });

  std::vector<State> samples;
  int successes = 0;
  OrderedJson run_list = OrderedJson::array();
  for (int index = 0; index < runs; ++index) {
    const Outcome& o = outcomes[index];
    successes += o.result.success;
    samples.insert(samples.end(), o.x_path.begin(), o.x_path.end());
    OrderedJson r;
    r["query"] = index / tests;
    r["test"] = index % tests;
    r["seed"] = o.seed;
    r["start"] = state_to_json(scenario.space, starts[index / tests]);
    r["success"] = o.result.success;
    r["iterations"] = o.result.iterations;
    r["tree_vertices"] = o.tree_vertices;
    r["path_vertices"] = o.result.path.size();
    r["samples_collected"] = o.x_path.size();
    run_list.push_back(r);
  }
  const std::string shape = std::to_string(starts.size()) + " construction queries x " +
                            std::to_string(tests) + " tests";
  if (samples.empty())
    throw std::runtime_error(scenario.name + ": S is empty: none of the " + std::to_string(runs) +
                             " U-PDF construction runs (" + shape + ") succeeded");

  const Interval rate = wilson_interval(successes, runs);
  OrderedJson info;
  info["base_seed"] = base;
  info["construction_queries"] = starts.size();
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

  return CollectionOutcome{std::move(dist), std::move(info), runs, successes, shape};
}

}  // namespace rrtbench::cli
