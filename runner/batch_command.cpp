// rrtbench batch: every random query of a scenario x trials with one planner and sampler, in
// parallel, summarised with 95% intervals. The calibration tool; `reproduce` runs whole plans.
#include <iostream>

#include "core/run_metrics/summary.h"
#include "runner/args.h"
#include "runner/commands.h"
#include "runner/engine/sinks.h"
#include "runner/experiment.h"
#include "runner/parallel.h"
#include "runner/plan_request.h"
#include "runner/scenario_arg.h"

namespace rrtbench::cli {
namespace {

OrderedJson interval_json(const Interval& i) {
  OrderedJson j;
  j["mean"] = i.estimate;
  j["ci95"] = {i.lower, i.upper};
  return j;
}

/// The summary line: the configuration, success with its Wilson interval, every other metric but
/// time as its spec summarises it (path metrics over successful runs), and successes per query.
OrderedJson batch_summary(const RunUnit& unit, int trials, std::uint64_t base, const std::vector<RunResult>& results) {
  const PlannerSetup& planner = unit.planners.front();
  const SamplerSetup& sampler = unit.samplers.front();
  std::vector<const MetricValues*> values;
  for (const RunResult& r : results) values.push_back(&r.metrics);
  const RunsSummary s = summarise_runs(values);
  OrderedJson summary;
  summary["scenario"] = unit.scenario->name;
  summary["planner"] = planner.name;
  summary["sampler"] = sampler.name;
  if (sampler.spec->needs_distribution) summary["distribution"] = unit.distribution_file;
  for (const auto& [key, value] : sampler.params.items()) summary[key] = value;
  summary["queries"] = unit.queries;
  summary["trials"] = trials;
  summary["runs"] = results.size();
  summary["base_seed"] = base;
  summary["success_rule"] = planner.spec->success_rule;
  const Interval& success = s.of("success");
  summary["success_rate"] = {{"estimate", success.estimate}, {"wilson95", {success.lower, success.upper}}};
  const auto& metrics = run_metrics();
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    if (metrics[m].timing || metrics[m].column == "success") continue;
    const std::string key = metrics[m].column +
                            (metrics[m].summary == MetricSummary::kMeanOverSuccesses ? "_successful" : "");
    summary[key] = interval_json(s.metric[m]);
  }
  std::vector<int> per_query(static_cast<std::size_t>(unit.queries), 0);
  for (const RunResult& r : results) per_query[static_cast<std::size_t>(r.key.query)] += r.success();
  summary["successes_per_query"] = per_query;
  return summary;
}

}  // namespace

int batch_command(const std::vector<std::string>& argv) {
  std::vector<std::string> flags = {"scenario", "planner", "trials", "seed", "jobs", "out", "queries", "max-iterations", "time-limit"};
  const std::vector<std::string> sampler = sampler_flags();
  flags.insert(flags.end(), sampler.begin(), sampler.end());
  const Args args(argv, flags);
  no_positional(args);
  Scenario scenario = load_scenario_or_throw(args.required("scenario"));
  const PlannerSetup planner = planner_for(args.get("planner").value_or(std::string(kDefaultPlanner)), scenario);
  const SamplerChoice sampler_choice(args, scenario);
  check_planner_takes_sampler(planner, sampler_choice.setup());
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

  RunUnit unit;
  unit.scenario = &scenario;
  unit.queries = scenario.random_queries.count;
  unit.planners = {planner};
  unit.samplers = {sampler_choice.setup()};
  unit.distribution = sampler_choice.distribution();
  unit.distribution_file = sampler_choice.distribution_file();
  std::vector<EngineRun> runs;
  for (int q = 0; q < unit.queries; ++q)
    for (int k = 0; k < trials; ++k) {
      RunKey key{scenario.name, std::string(kBaseVariant), planner.name, sampler_choice.name(), q, k};
      runs.push_back(EngineRun{0, 0, 0, key, run_seed(base, key.identity())});
    }
  RunEngine engine({unit}, jobs);
  const std::vector<RunResult> results = engine.run(runs, {});
  if (auto out = args.get("out")) JsonLinesSink(*out, scenario.space).finish(results);
  std::cout << batch_summary(engine.unit(0), trials, base, results).dump() << "\n";
  return 0;
}

}  // namespace rrtbench::cli
