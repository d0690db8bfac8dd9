// rrtbench batch: every random query of a scenario x trials with one planner and sampler, in
// parallel, summarised with 95% intervals. The calibration tool; `reproduce` runs whole plans.
#include <iostream>
#include <sstream>

#include "core/record.h"
#include "core/run_metrics/summary.h"
#include "core/scenario.h"
#include "core/seeding.h"
#include "runner/args.h"
#include "runner/atomic_file.h"
#include "runner/commands.h"
#include "runner/experiment.h"
#include "runner/parallel.h"
#include "runner/plan_request.h"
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
  std::vector<std::string> flags = {"scenario", "planner", "trials", "seed", "jobs", "out", "queries", "max-iterations", "time-limit"};
  const std::vector<std::string> sampler = sampler_flags();
  flags.insert(flags.end(), sampler.begin(), sampler.end());
  const Args args(argv, flags);
  no_positional(args);
  Scenario scenario = load_scenario_or_throw(args.required("scenario"));
  const PlannerSpec& planner = planner_for(args.get("planner").value_or(std::string(kDefaultPlanner)), scenario);
  const SamplerChoice sampler_choice(args, scenario);
  const int trials = static_cast<int>(parse_integer(args.get("trials").value_or("10"), "--trials", 1, 1'000'000));
  const std::uint64_t base = static_cast<std::uint64_t>(
      parse_integer(args.get("seed").value_or("1"), "--seed", 0, std::numeric_limits<long long>::max()));
  const int jobs = static_cast<int>(parse_integer(args.get("jobs").value_or(std::to_string(default_jobs())), "--jobs", 1, 1024));
  if (auto m = args.get("max-iterations"))
    scenario.planner.max_iterations = static_cast<int>(parse_integer(*m, "--max-iterations", 0, 100'000'000));
  if (auto t = args.get("time-limit")) scenario.planner.time_limit_s = parse_time_limit(*t);
  if (auto q = args.get("queries"))
    scenario.random_queries.count = static_cast<int>(parse_integer(*q, "--queries", 1, 1'000'000));
  if (static_cast<long long>(scenario.random_queries.count) * trials > kMaxPlanRuns)
    throw UsageError("--queries x --trials: " + std::to_string(static_cast<long long>(scenario.random_queries.count) * trials) +
                     " runs, more than one batch holds (" + std::to_string(kMaxPlanRuns) + ")");
  const ScenarioSetup setup = build_setup(scenario);
  const Problem problem = setup.problem(scenario);
  const std::vector<State> starts = random_query_starts(scenario, setup);
  const int queries = static_cast<int>(starts.size());
  const int runs = queries * trials;
  const auto section = scenario.planner.sections.find(planner.name);
  const Json* planner_section = section == scenario.planner.sections.end() ? nullptr : &section->second;

  std::vector<RunRecord> records(static_cast<std::size_t>(runs));
  std::vector<std::unique_ptr<Planner>> planners(static_cast<std::size_t>(jobs));
  std::vector<std::unique_ptr<Sampler>> worker_samplers(static_cast<std::size_t>(jobs));
  parallel_for(runs, jobs, [&](int index, int worker) {
    if (!planners[worker]) {
      planners[worker] = planner.build(problem, planner_section);
      worker_samplers[worker] = sampler_choice.build();
    }
    const int query = index / trials, trial = index % trials;
    const std::uint64_t seed =
        run_seed(base, RunIdentity{.task = scenario.name,
                                   .variant = kBaseVariant,
                                   .planner = planner.name,
                                   .sampler = sampler_choice.name(),
                                   .query = static_cast<std::uint64_t>(query),
                                   .trial = static_cast<std::uint64_t>(trial)});
    Planner& p = *planners[worker];
    Rng rng(seed);
    const PlanOutcome outcome = p.plan(starts[query], *worker_samplers[worker], rng);
    RunRecord& r = records[index];
    r = make_record(planner, scenario, sampler_choice, problem, seed, starts[query], outcome, p.tree());
    r.query = query;
    r.trial = trial;
  });

  if (auto out = args.get("out")) {
    std::string lines;
    for (const RunRecord& r : records) lines += record_to_json(r, scenario.space).dump() + "\n";
    write_file_atomically(*out, lines);
  }
  std::vector<const MetricValues*> values;
  for (const RunRecord& r : records) values.push_back(&r.metrics);
  const RunsSummary s = summarise_runs(values);
  OrderedJson summary;
  summary["scenario"] = scenario.name;
  summary["planner"] = planner.name;
  summary["sampler"] = sampler_choice.name();
  RunRecord options;
  sampler_choice.annotate(options);
  if (!options.distribution.empty()) summary["distribution"] = options.distribution;
  for (const auto& [key, value] : options.sampler_params.items()) summary[key] = value;
  summary["queries"] = queries;
  summary["trials"] = trials;
  summary["runs"] = runs;
  summary["base_seed"] = base;
  summary["success_rule"] = planner.success_rule;
  const Interval& success = s.of("success");
  summary["success_rate"] = {{"estimate", success.estimate}, {"wilson95", {success.lower, success.upper}}};
  // Every other metric but time, as its spec summarises it (path metrics over successful runs).
  const auto& metrics = run_metrics();
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    if (metrics[m].timing || metrics[m].column == "success") continue;
    const std::string key = metrics[m].column +
                            (metrics[m].summary == MetricSummary::kMeanOverSuccesses ? "_successful" : "");
    summary[key] = interval_json(s.metric[m]);
  }
  std::vector<int> per_query(static_cast<std::size_t>(queries), 0);
  for (const RunRecord& r : records) per_query[r.query] += r.outcome.success;
  summary["successes_per_query"] = per_query;
  std::cout << summary.dump() << "\n";
  return 0;
}

}  // namespace rrtbench::cli
