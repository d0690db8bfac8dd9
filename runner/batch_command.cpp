// rrtbench batch: every random query of a scenario x trials with one sampler, in parallel,
// summarised with 95% intervals. The calibration tool; `reproduce` runs whole plans.
#include <iostream>
#include <sstream>

#include "core/record.h"
#include "core/scenario.h"
#include "core/seeding.h"
#include "core/stats.h"
#include "runner/args.h"
#include "runner/atomic_file.h"
#include "runner/commands.h"
#include "runner/parallel.h"
#include "runner/sampler_choice.h"
#include "runner/scenario_arg.h"

namespace rrtbench::cli {
namespace {

OrderedJson interval_json(const Interval& i) {
  OrderedJson j;
  j["mean"] = i.estimate;
  j["ci95"] = {i.lower, i.upper};
  return j;
}

}  // namespace

int batch_command(const std::vector<std::string>& argv) {
  std::vector<std::string> flags = {"scenario", "trials", "seed", "jobs", "out", "queries", "max-iterations"};
  flags.insert(flags.end(), kSamplerFlags.begin(), kSamplerFlags.end());
  const Args args(argv, flags);
  no_positional(args);
  Scenario scenario = load_scenario_or_throw(args.required("scenario"));
  const SamplerChoice sampler_choice(args, scenario);
  const int trials = static_cast<int>(parse_integer(args.get("trials").value_or("10"), "--trials", 1, 1'000'000));
  const std::uint64_t base = static_cast<std::uint64_t>(
      parse_integer(args.get("seed").value_or("1"), "--seed", 0, std::numeric_limits<long long>::max()));
  const int jobs = static_cast<int>(parse_integer(args.get("jobs").value_or(std::to_string(default_jobs())), "--jobs", 1, 1024));
  if (auto m = args.get("max-iterations"))
    scenario.planner.max_iterations = static_cast<int>(parse_integer(*m, "--max-iterations", 0, 100'000'000));
  if (auto q = args.get("queries"))
    scenario.random_queries.count = static_cast<int>(parse_integer(*q, "--queries", 1, 1'000'000));
  const ScenarioSetup setup = build_setup(scenario);
  const std::vector<State> starts = random_query_starts(scenario, setup);
  const int queries = static_cast<int>(starts.size());
  const int runs = queries * trials;

  std::vector<RunRecord> records(static_cast<std::size_t>(runs));
  std::vector<std::unique_ptr<Rrt>> planners(static_cast<std::size_t>(jobs));
  std::vector<std::unique_ptr<Sampler>> worker_samplers(static_cast<std::size_t>(jobs));
  parallel_for(runs, jobs, [&](int index, int worker) {
    if (!planners[worker]) {
      planners[worker] = std::make_unique<Rrt>(setup.problem(scenario));
      worker_samplers[worker] = sampler_choice.build();
    }
    const int query = index / trials, trial = index % trials;
    const std::uint64_t seed = run_seed(base, scenario.name, sampler_choice.name(), query, trial);
    Rrt& rrt = *planners[worker];
    rrt.set_start(starts[query]);
    Rng rng(seed);
    records[index] = RunRecord{.planner = {},
                               .sampling = {},
                               .success_rule = kSuccessRule,
                               .scenario = scenario.name,
                               .scenario_hash = scenario.content_hash,
                               .sampler = {},  // set by annotate() below
                               .distribution = {},
                               .draw = {},
                               .uniform_mix = 0.0,
                               .seed = seed,
                               .query = query,
                               .trial = trial,
                               .start = starts[query],
                               .goal = scenario.goal,
                               .result = rrt.plan(*worker_samplers[worker], rng)};
    sampler_choice.annotate(records[index]);
  });

  int successes = 0;
  std::vector<double> density, connectivity, path_vertices, path_m, iterations;
  for (const RunRecord& r : records) {
    successes += r.result.success;
    density.push_back(r.result.tree_vertices);
    connectivity.push_back(r.result.connectivity);
    iterations.push_back(r.result.iterations);
    if (r.result.success) {
      path_vertices.push_back(r.result.path_vertices);
      path_m.push_back(r.result.path_length_m);
    }
  }
  if (auto out = args.get("out")) {
    std::string lines;
    for (const RunRecord& r : records) lines += record_to_json(r, scenario.space).dump() + "\n";
    write_file_atomically(*out, lines);
  }
  const Interval success = wilson_interval(successes, runs);
  OrderedJson summary;
  summary["scenario"] = scenario.name;
  summary["sampler"] = sampler_choice.name();
  RunRecord options;
  sampler_choice.annotate(options);
  if (!options.distribution.empty()) {
    summary["distribution"] = options.distribution;
    summary["draw"] = options.draw;
    summary["uniform_mix"] = options.uniform_mix;
  }
  summary["queries"] = queries;
  summary["trials"] = trials;
  summary["runs"] = runs;
  summary["base_seed"] = base;
  summary["success_rule"] = kSuccessRule;
  summary["success_rate"] = {{"estimate", success.estimate}, {"wilson95", {success.lower, success.upper}}};
  summary["tree_vertices"] = interval_json(mean_interval(density));
  summary["connectivity"] = interval_json(mean_interval(connectivity));
  summary["iterations"] = interval_json(mean_interval(iterations));
  summary["path_vertices_successful"] = interval_json(mean_interval(path_vertices));
  summary["path_length_m_successful"] = interval_json(mean_interval(path_m));
  std::vector<int> per_query(static_cast<std::size_t>(queries), 0);
  for (const RunRecord& r : records) per_query[r.query] += r.result.success;
  summary["successes_per_query"] = per_query;
  std::cout << summary.dump() << "\n";
  return 0;
}

}  // namespace rrtbench::cli
