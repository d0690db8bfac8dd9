// rrtbench-ompl compare: per scenario, planner and trial, with the U-PDF sampler, rrtbench's
// planner and its OMPL counterparts (registered planners: ompl_planner_specs.cpp) in one process
// through the engine on one worker, their order rotating from trial to trial so none always runs
// on a warmer cache. For --planners rrt (the default):
//   rrt                  rrtbench's RRT, x_rand from the run's rrtbench Rng;
//   ompl-rrt             control::RRT with OMPL's own uniform sampler, seeded from the same seed
//                        (an independent stream: the success rates are compared statistically);
//   ompl-rrt-same-draws  control::RRT drawing rrtbench's x_rand from the same Rng (the same work
//                        as rrtbench's run: its tree must be rrtbench's, and it is checked).
// For --planners sst (needs the native planner "sst" in the registry, and /planner/sst):
//   sst                  rrtbench's SST with /planner/sst's radii and, whatever the scenario says,
//                        --sst-extension (default random_input), x_rand from the run's Rng;
//   ompl-sst             control::SST with /planner/sst's radii and OMPL's own draws (x_rand and
//                        the input), seeded from the same seed: compared statistically. OMPL's SST
//                        extends by one random input, so random_input is the native sst's
//                        like-for-like setting (a note says when --sst-extension is not).
// --success-rule sets the OMPL RRT runs' goal test (rrtbench's is always msl_nearest_vertex; with
// any_vertex_within_tolerance, "same tree" counts the runs whose outcome the rule left alone).
// Every run plans the scenario's construction query (query -1 in the key). Writes DIR/runs.csv
// (rrtbench's runs.csv schema: the contender in the planner column, a native planner's
// --sst-extension override as the variant, e.g. random_input),
// DIR/summary.csv and DIR/summary.md (per scenario and contender: success with its Wilson 95%
// interval and its difference from its rrtbench planner's with a 95% interval, tree density with
// its 95% interval, iterations per second over all runs, and rrtbench's throughput over each),
// DIR/metrics.json, DIR/manifest.json, and DIR/ompl/SCENARIO[.VARIANT].log (the runs as OMPL
// benchmark logs, runner/ompl_log.h).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "core/planning/sst.h"
#include "core/run_metrics/summary.h"
#include "ompl_bridge/ompl_commands.h"
#include "ompl_bridge/ompl_planner.h"
#include "ompl_bridge/ompl_sst_planner.h"
#include "runner/args.h"
#include "runner/atomic_file.h"
#include "runner/dir_lock.h"
#include "runner/engine/engine.h"
#include "runner/engine/planners.h"
#include "runner/engine/sinks.h"
#include "runner/manifest.h"
#include "runner/ompl_log.h"
#include "runner/plan_request.h"
#include "runner/provenance.h"
#include "runner/runs_csv.h"
#include "runner/scenario_arg.h"

namespace rrtbench::omplbridge {
namespace {

using cli::RunResult;

struct CompareOptions {
  std::string out_dir;
  int trials = 100;
  std::uint64_t base_seed = 1;
  std::optional<int> max_iterations;
  SuccessRule rule = SuccessRule::kMslNearestVertex;
  std::string sst_extension = "random_input";
  std::vector<std::string> planners;  // native planners, each with its OMPL counterparts
};

CompareOptions parse_options(const cli::Args& args) {
  using cli::UsageError;
  if (args.positional().empty()) throw UsageError("expected one or more scenario files");
  CompareOptions o;
  o.out_dir = args.required("out");
  o.trials = static_cast<int>(cli::parse_integer(args.get("trials").value_or("100"), "--trials", 1, 1'000'000));
  o.base_seed = static_cast<std::uint64_t>(
      cli::parse_integer(args.get("seed").value_or("1"), "--seed", 0, std::numeric_limits<long long>::max()));
  if (auto m = args.get("max-iterations"))
    o.max_iterations = static_cast<int>(cli::parse_integer(*m, "--max-iterations", 0, 100'000'000));
  if (auto r = args.get("success-rule")) {
    try {
      o.rule = parse_success_rule(*r);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--success-rule: ") + e.what());
    }
  }
  o.sst_extension = args.get("sst-extension").value_or("random_input");
  if (!parse_sst_extension(o.sst_extension))
    throw UsageError("--sst-extension: \"" + o.sst_extension + "\" is not random_input or select_input");
  const std::string list = args.get("planners").value_or("rrt");
  for (std::size_t b = 0, e; b <= list.size(); b = e + 1) {
    e = list.find(',', b);
    if (e == std::string::npos) e = list.size();
    const std::string name = list.substr(b, e - b);
    if (name != "rrt" && name != "sst")
      throw UsageError("--planners: \"" + name + "\" has no OMPL counterpart here (known: rrt, sst)");
    o.planners.push_back(name);
  }
  return o;
}

/// One comparison: a scenario and a native planner with its OMPL counterparts, the native first.
struct Comparison {
  const Scenario* scenario = nullptr;
  std::size_t unit = 0;
  std::vector<std::vector<RunResult>> runs;  // per contender, in trial order
};

/// The unit of (scenario, native planner): its contenders and, for sst, the section with
/// --sst-extension. OMPL's SST extends by one random input: its like-for-like native
/// counterpart does too, unless --sst-extension says otherwise; a run planned with another
/// extension than the scenario's is a variant of it, and its key says so.
cli::RunUnit comparison_unit(const Scenario& scenario, const std::string& native, const CompareOptions& o) {
  cli::RunUnit unit;
  unit.scenario = &scenario;
  cli::PlannerSetup base = cli::planner_for(native, scenario);
  if (native == "sst" && base.section && base.section->is_object()) {
    if (base.section->value("extension", "select_input") != o.sst_extension) unit.variant = o.sst_extension;
    (*base.section)["extension"] = o.sst_extension;
  }
  unit.planners.push_back(base);
  unit.samplers = {cli::SamplerSetup{"uniform", &sampler_spec("uniform"), Json::object()}};
  if (native == "rrt") {
    const Json rule = {{"success_rule", success_rule_name(o.rule)}};
    for (const char* name : {"ompl-rrt", "ompl-rrt-same-draws"})
      unit.planners.push_back(cli::PlannerSetup{name, &cli::registered_planner(name), rule});
  } else {
    const std::string extension = read_sst_section(*base.section, scenario.model.step.step_s).extension;
    if (extension != "random_input")
      std::cerr << scenario.name << ": note: /planner/sst/extension is " << extension
                << "; OMPL's SST extends by one random input, so sst and ompl-sst differ there too\n";
    unit.planners.push_back(cli::PlannerSetup{"ompl-sst", &cli::registered_planner("ompl-sst"), base.section});
  }
  return unit;
}

/// Trial t runs every contender on the reference's seed (query -1: the construction query),
/// starting with contender t mod n.
std::vector<cli::EngineRun> comparison_runs(const cli::RunUnit& unit, std::size_t u, const CompareOptions& o) {
  std::vector<cli::EngineRun> runs;
  const int n = static_cast<int>(unit.planners.size());
  for (int t = 0; t < o.trials; ++t) {
    const cli::RunKey reference{unit.scenario->name, unit.variant, unit.planners.front().name, "uniform", -1, t};
    const std::uint64_t seed = run_seed(o.base_seed, reference.identity());
    for (int k = 0; k < n; ++k) {
      const int c = (t + k) % n;
      cli::RunKey key = reference;
      key.planner = unit.planners[static_cast<std::size_t>(c)].name;
      runs.push_back(cli::EngineRun{u, c, 0, key, seed});
    }
  }
  return runs;
}

/// The outcome fields two runs growing the same tree share (time excluded).
bool same_outcome(const RunResult& a, const RunResult& b) {
  if (a.detail->outcome.goal_vertex != b.detail->outcome.goal_vertex ||
      a.detail->outcome.goal_distance != b.detail->outcome.goal_distance)
    return false;
  const auto& metrics = run_metrics();
  for (std::size_t m = 0; m < metrics.size(); ++m)
    if (!metrics[m].timing && a.metrics[m] != b.metrics[m]) return false;
  return true;
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

/// Iterations and planner time over a contender's runs.
std::pair<double, double> throughput(const std::vector<RunResult>& list) {
  double iterations = 0.0, time = 0.0;
  for (const RunResult& r : list) {
    iterations += r.detail->outcome.iterations;
    time += r.detail->outcome.time_s;
  }
  return {iterations, time};
}

RunsSummary summarise(const std::vector<RunResult>& list) {
  std::vector<const MetricValues*> v;
  for (const RunResult& r : list) v.push_back(&r.metrics);
  return summarise_runs(v);
}

/// summary.csv's and summary.md's rows of one comparison: per contender, success with its Wilson
/// interval and its difference from the native planner's (independent draws: Newcombe's
/// interval; the same draws pair up by trial: a t interval on the per-trial differences, 0 for
/// equal trees), tree density, best cost, iterations per second and the native one's ratio.
void summary_rows(const Comparison& cmp, const cli::RunUnit& unit, std::ostringstream& csv, std::ostringstream& md) {
  const RunsSummary ours = summarise(cmp.runs[0]);
  const auto [our_iterations, our_time] = throughput(cmp.runs[0]);
  const double our_rate = our_time > 0.0 ? our_iterations / our_time : 0.0;
  const std::size_t trials = cmp.runs[0].size();
  for (std::size_t c = 0; c < cmp.runs.size(); ++c) {
    const cli::PlannerSetup& who = unit.planners[c];
    const bool reference = c == 0, same_draws = who.spec->sampling == "rrtbench";
    const RunsSummary s = reference ? ours : summarise(cmp.runs[c]);
    const auto [iterations, time] = throughput(cmp.runs[c]);
    const double rate = time > 0.0 ? iterations / time : 0.0;
    const double ratio = rate > 0.0 ? our_rate / rate : 0.0;
    int same_tree = 0;
    for (std::size_t t = 0; t < trials; ++t) same_tree += same_outcome(cmp.runs[0][t], cmp.runs[c][t]);
    Interval diff = proportion_difference_interval(s.successes, s.runs, ours.successes, ours.runs);
    if (same_draws) {
      std::vector<double> paired;
      for (std::size_t t = 0; t < trials; ++t)
        paired.push_back(static_cast<double>(cmp.runs[c][t].success()) - cmp.runs[0][t].success());
      diff = mean_interval(paired);
    }
    const Interval& success = s.of("success");
    const Interval& density = s.of("tree_vertices");
    const Interval& cost = s.of("best_cost");
    const bool costed = !std::isnan(cost.estimate);  // no successful run, no cost
    const std::string same = same_draws ? std::to_string(same_tree) : "";
    const std::string& name = cmp.scenario->name;
    csv << name << "," << who.name << "," << s.runs << "," << s.successes << "," << fixed(success.estimate, 4) << ","
        << fixed(success.lower, 4) << "," << fixed(success.upper, 4) << "," << fixed(density.estimate, 1) << ","
        << fixed(density.lower, 1) << "," << fixed(density.upper, 1) << "," << static_cast<long long>(iterations)
        << "," << fixed(time, 4) << "," << fixed(rate, 0) << "," << fixed(ratio, 2) << ","
        << (reference ? ",," : fixed(diff.estimate, 4) + "," + fixed(diff.lower, 4) + "," + fixed(diff.upper, 4))
        << "," << same << ","
        << (costed ? fixed(cost.estimate, 4) + "," + fixed(cost.lower, 4) + "," + fixed(cost.upper, 4) : ",,") << "\n";
    md << "| " << name << " | " << who.name << " | " << fixed(success.estimate, 3) << " [" << fixed(success.lower, 3)
       << ", " << fixed(success.upper, 3) << "] | "
       << (reference ? "—" : fixed(diff.estimate, 3) + " [" + fixed(diff.lower, 3) + ", " + fixed(diff.upper, 3) + "]")
       << " | " << fixed(density.estimate, 0) << " [" << fixed(density.lower, 0) << ", " << fixed(density.upper, 0)
       << "] | " << (costed ? fixed(cost.estimate, 4) + " [" + fixed(cost.lower, 4) + ", " + fixed(cost.upper, 4) + "]" : "—")
       << " | " << fixed(rate / 1000.0, 1) << "k | " << (reference ? "—" : fixed(ratio, 1) + "×") << " | "
       << (same_draws ? same + " / " + std::to_string(trials) : "—") << " |\n";
  }
}

/// The runs as OMPL benchmark logs (runner/ompl_log.h), so OMPL's planners and rrtbench's load
/// into one Planner Arena database beside a reproduce run's DIR/ompl/*.log.
cli::OmplLogHeader log_header(const CompareOptions& o, const std::vector<Scenario>& scenarios,
                              const std::vector<RunResult>& rows) {
  cli::OmplLogHeader log;
  log.plan = "compare";
  log.commit = cli::git_commit() + (cli::git_dirty() ? " (with uncommitted changes)" : "");
  const OrderedJson machine = cli::machine_json();
  log.host = machine.value("host", "");
  log.cpu = cli::machine_text(machine);
  log.date = cli::iso_utc(std::time(nullptr));
  log.base_seed = o.base_seed;
  bool time_limited = false;
  for (const RunResult& r : rows)
    for (const Scenario& sc : scenarios)
      if (sc.name == r.key.task) {
        log.scenario_hash[{r.key.task, r.key.variant}] = hash_hex(sc.content_hash);
        if (std::isfinite(sc.planner.time_limit_s)) {
          log.time_limit_s[{r.key.task, r.key.variant}] = sc.planner.time_limit_s;
          time_limited = true;
        }
      }
  log.setup = "rrtbench-ompl compare: rrtbench's planners and OMPL's on the scenario's construction query, " +
              std::to_string(o.trials) + " trials each with U-PDF, the planners alternating in one process. A run stops "
              "as its planner does (RRT at the first solution or the end of the iteration budget, SST after the "
              "whole budget)" +
              (time_limited ? std::string(", or when its scenario's time limit is spent (then its results depend on "
                                          "the machine); no memory limit.")
                            : std::string("; no time or memory limit."));
  for (const RunResult& r : rows)
    if (!r.detail->implementation.empty()) log.implementation[r.key.planner] = r.detail->implementation;
  return log;
}

void write_outputs(const CompareOptions& o, const std::vector<std::string>& argv, const std::vector<Scenario>& scenarios,
                   const std::vector<RunResult>& rows, const std::string& summary_csv, const std::string& md) {
  OrderedJson manifest;
  manifest["command"] = "rrtbench-ompl compare";
  manifest["arguments"] = argv;
  manifest["ompl_planner"] = planner_name();
  manifest["ompl_sst_planner"] = sst_planner_name();
  manifest["ompl_success_rule"] = success_rule_name(o.rule);
  manifest["trials"] = o.trials;
  manifest["seed"] = o.base_seed;
  manifest["git_commit"] = cli::git_commit();
  manifest["git_dirty"] = cli::git_dirty();
  manifest["machine"] = cli::machine_json();
  manifest["runs_csv_version"] = cli::runs_csv_version();
  const std::filesystem::path dir(o.out_dir);
  cli::RunsCsvSink((dir / "runs.csv")).finish(rows);
  cli::write_file_atomically((dir / "summary.csv").string(), summary_csv);
  cli::write_file_atomically((dir / "summary.md").string(), md);
  cli::write_metrics_description(o.out_dir);
  cli::write_file_atomically((dir / "manifest.json").string(), manifest.dump(2) + "\n");
  cli::OmplLogSink(log_header(o, scenarios, rows), dir / "ompl").finish(rows);
}

}  // namespace

int compare_command(const std::vector<std::string>& argv) {
  const cli::Args args(argv, {"out", "trials", "seed", "max-iterations", "success-rule", "planners", "sst-extension"});
  const CompareOptions o = parse_options(args);
  std::vector<Scenario> scenarios;
  for (const std::string& file : args.positional()) scenarios.push_back(cli::load_scenario_or_throw(file));
  std::filesystem::create_directories(o.out_dir);
  const cli::DirLock lock(o.out_dir);  // held to the end: one writer of the directory at a time

  std::vector<cli::RunUnit> units;
  std::vector<Comparison> comparisons;
  std::vector<cli::EngineRun> runs;
  for (Scenario& scenario : scenarios) {
    if (o.max_iterations) scenario.planner.max_iterations = *o.max_iterations;
    for (const std::string& native : o.planners) {
      units.push_back(comparison_unit(scenario, native, o));
      comparisons.push_back(Comparison{&scenario, units.size() - 1, {}});
      const std::vector<cli::EngineRun> mine = comparison_runs(units.back(), units.size() - 1, o);
      runs.insert(runs.end(), mine.begin(), mine.end());
    }
  }
  cli::RunEngine engine(units, 1);  // one worker: the contenders' times are comparable
  cli::Progress progress(static_cast<int>(runs.size()), 0);
  cli::ProgressSink progress_sink(progress);
  std::vector<RunResult> results = engine.run(runs, {&progress_sink});
  for (Comparison& c : comparisons) c.runs.resize(units[c.unit].planners.size());
  for (std::size_t i = 0; i < runs.size(); ++i)
    comparisons[runs[i].unit].runs[static_cast<std::size_t>(runs[i].planner)].push_back(std::move(results[i]));

  std::ostringstream summary_csv, md;
  summary_csv << "scenario,planner,runs,successes,success_rate,success_lo,success_hi,"
                 "tree_density,tree_density_lo,tree_density_hi,iterations,time_s,iterations_per_s,"
                 "rrtbench_speed_ratio,success_minus_rrtbench,success_minus_rrtbench_lo,"
                 "success_minus_rrtbench_hi,same_tree_runs,best_cost,best_cost_lo,best_cost_hi\n";
  md << "| scenario | planner | success (95% CI) | success − rrtbench's (95% CI) | "
        "tree density (95% CI) | best cost over successes (95% CI) | iterations/s | rrtbench's speed over it | "
        "same tree as rrtbench |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  std::vector<RunResult> rows;  // per comparison and contender, in trial order
  for (const Comparison& c : comparisons) {
    summary_rows(c, units[c.unit], summary_csv, md);
    for (const auto& list : c.runs) rows.insert(rows.end(), list.begin(), list.end());
  }
  write_outputs(o, argv, scenarios, rows, summary_csv.str(), md.str());
  std::cout << md.str();
  return 0;
}

}  // namespace rrtbench::omplbridge
