// rrtbench collect: Algorithm 1. Runs the scenario's construction queries x tests with U-PDF
// (in parallel; results keyed by (query, test), so the file does not depend on --jobs), keeps
// X_path of every successful run, and writes S with its histograms as a distribution file.
#include <iostream>

#include "core/collect.h"
#include "core/distribution.h"
#include "core/record.h"
#include "core/samplers/uniform_sampler.h"
#include "core/seeding.h"
#include "core/stats.h"
#include "runner/args.h"
#include "runner/atomic_file.h"
#include "runner/commands.h"
#include "runner/parallel.h"
#include "runner/scenario_arg.h"

namespace rrtbench::cli {

int collect_command(const std::vector<std::string>& argv) {
  const Args args(argv, {"scenario", "seed", "jobs", "out"});
  no_positional(args);
  const Scenario scenario = load_scenario_or_throw(args.required("scenario"));
  const std::string out = args.required("out");
  const std::uint64_t base = static_cast<std::uint64_t>(
      parse_integer(args.get("seed").value_or("1"), "--seed", 0, std::numeric_limits<long long>::max()));
  const int jobs = static_cast<int>(
      parse_integer(args.get("jobs").value_or(std::to_string(default_jobs())), "--jobs", 1, 1024));

  const ScenarioSetup setup = build_setup(scenario);
  const std::vector<State> starts = construction_starts(scenario, setup);
  const int tests = scenario.collection.tests;
  const int runs = static_cast<int>(starts.size()) * tests;

  struct Outcome {
    std::uint64_t seed = 0;
    PlanResult result;
    std::vector<State> x_path;
  };
  std::vector<Outcome> outcomes(static_cast<std::size_t>(runs));
  std::vector<std::unique_ptr<Rrt>> planners(static_cast<std::size_t>(jobs));
  parallel_for(runs, jobs, [&](int index, int worker) {
    if (!planners[worker]) planners[worker] = std::make_unique<Rrt>(setup.problem(scenario));
    const int query = index / tests, test = index % tests;
    Outcome& o = outcomes[index];
    o.seed = run_seed(base, scenario.name, "collect", query, test);
    Rrt& rrt = *planners[worker];
    rrt.set_start(starts[query]);
    UniformSampler uniform(scenario.space);  // Algorithm 1 collects from U-PDF runs
    Rng rng(o.seed);
    o.result = rrt.plan(uniform, rng);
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
    r["tree_vertices"] = o.result.tree_vertices;
    r["path_vertices"] = o.result.path_vertices;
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
  info["success_rule"] = kSuccessRule;
  info["run_list"] = run_list;
  const Distribution dist = make_distribution(scenario.name, scenario.content_hash, scenario.space,
                                              samples, scenario.collection.bins,
                                              scenario.collection.joint_bins);
  write_file_atomically(out, distribution_to_json(dist, info).dump() + "\n");

  OrderedJson summary;
  summary["scenario"] = scenario.name;
  summary["out"] = out;
  summary["runs"] = runs;
  summary["shape"] = shape;
  summary["successes"] = successes;
  summary["success_rate"] = {{"estimate", rate.estimate}, {"wilson95", {rate.lower, rate.upper}}};
  summary["m"] = samples.size();
  std::cout << summary.dump() << "\n";
  return 0;
}

}  // namespace rrtbench::cli
