// rrtbench-ompl compare: per scenario, planner and trial, with the U-PDF sampler, rrtbench's
// planner and its OMPL counterparts in one process, their order rotating from trial to trial so
// none always runs on a warmer cache. For --planners rrt (the default):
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
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>

#include "core/planning/planner_registry.h"
#include "core/planning/sst.h"
#include "core/run_metrics/summary.h"
#include "core/samplers/uniform_sampler.h"
#include "ompl_bridge/ompl_commands.h"
#include "ompl_bridge/ompl_planner.h"
#include "ompl_bridge/ompl_sst_planner.h"
#include "runner/args.h"
#include "runner/atomic_file.h"
#include "runner/csv.h"
#include "runner/dir_lock.h"
#include "runner/manifest.h"
#include "runner/ompl_log.h"
#include "runner/plan_request.h"
#include "runner/provenance.h"
#include "runner/runs_csv.h"
#include "runner/scenario_arg.h"

namespace rrtbench::omplbridge {
namespace {

/// One planner of the comparison: rrtbench's own (reference empty) or an OMPL counterpart of
/// `reference`, run on the same seeds.
struct Contender {
  std::string name;
  std::string reference;    // the rrtbench planner it is compared with; empty for that planner
  bool same_draws = false;  // draws rrtbench's x_rand: must grow the reference's tree
  std::function<PlanOutcome(std::uint64_t seed)> run;
  std::function<const Tree&()> tree;
};

struct Run {
  cli::RunResult row;
  PlanOutcome outcome;
};

/// The outcome fields two runs growing the same tree share (time excluded).
bool same_outcome(const Run& a, const Run& b) {
  if (a.outcome.goal_vertex != b.outcome.goal_vertex || a.outcome.goal_distance != b.outcome.goal_distance)
    return false;
  const auto& metrics = run_metrics();
  for (std::size_t m = 0; m < metrics.size(); ++m)
    if (!metrics[m].timing && a.row.metrics[m] != b.row.metrics[m]) return false;
  return true;
}

/// /planner/sst for OMPL's SST; throws UsageError when it is missing or wrong.
SstSection sst_section(const Scenario& scenario, const Json* section) {
  if (!section) throw cli::UsageError("planner sst needs its parameters in " + scenario.file + " at /planner/sst");
  try {
    return read_sst_section(*section, scenario.model.step.step_s);
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(scenario.file + ": " + e.what());
  }
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

int compare_command(const std::vector<std::string>& argv) {
  using cli::UsageError;
  const cli::Args args(argv, {"out", "trials", "seed", "max-iterations", "success-rule", "planners", "sst-extension"});
  if (args.positional().empty()) throw UsageError("expected one or more scenario files");
  const std::string out_dir = args.required("out");
  const int trials = static_cast<int>(cli::parse_integer(args.get("trials").value_or("100"), "--trials", 1, 1'000'000));
  const auto base_seed = static_cast<std::uint64_t>(cli::parse_integer(
      args.get("seed").value_or("1"), "--seed", 0, std::numeric_limits<long long>::max()));
  std::optional<int> max_iterations;
  if (auto m = args.get("max-iterations"))
    max_iterations = static_cast<int>(cli::parse_integer(*m, "--max-iterations", 0, 100'000'000));
  SuccessRule rule = SuccessRule::kMslNearestVertex;
  if (auto r = args.get("success-rule")) {
    try {
      rule = parse_success_rule(*r);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--success-rule: ") + e.what());
    }
  }
  const std::string sst_extension = args.get("sst-extension").value_or("random_input");
  if (!parse_sst_extension(sst_extension))
    throw UsageError("--sst-extension: \"" + sst_extension + "\" is not random_input or select_input");
  std::vector<std::string> planners;
  {
    std::string list = args.get("planners").value_or("rrt");
    for (std::size_t b = 0, e; b <= list.size(); b = e + 1) {
      e = list.find(',', b);
      if (e == std::string::npos) e = list.size();
      const std::string name = list.substr(b, e - b);
      if (name != "rrt" && name != "sst")
        throw UsageError("--planners: \"" + name + "\" has no OMPL counterpart here (known: rrt, sst)");
      planners.push_back(name);
    }
  }
  std::vector<Scenario> scenarios;
  for (const std::string& file : args.positional()) scenarios.push_back(cli::load_scenario_or_throw(file));
  std::filesystem::create_directories(out_dir);
  const cli::DirLock lock(out_dir);  // held to the end: one writer of the directory at a time

  std::string runs_csv = cli::runs_csv_header();
  std::vector<cli::RunResult> all_rows;  // for the OMPL benchmark logs
  std::ostringstream summary_csv, md;
  summary_csv << "scenario,planner,runs,successes,success_rate,success_lo,success_hi,"
                 "tree_density,tree_density_lo,tree_density_hi,iterations,time_s,iterations_per_s,"
                 "rrtbench_speed_ratio,success_minus_rrtbench,success_minus_rrtbench_lo,"
                 "success_minus_rrtbench_hi,same_tree_runs,best_cost,best_cost_lo,best_cost_hi\n";
  md << "| scenario | planner | success (95% CI) | success − rrtbench's (95% CI) | "
        "tree density (95% CI) | best cost over successes (95% CI) | iterations/s | rrtbench's speed over it | "
        "same tree as rrtbench |\n"
        "|---|---|---|---|---|---|---|---|---|\n";

  for (Scenario& scenario : scenarios) {
    if (max_iterations) scenario.planner.max_iterations = *max_iterations;
    const ScenarioSetup setup = build_setup(scenario);
    const Problem problem = setup.problem(scenario);
    UniformSampler sampler(scenario.space);
    for (const std::string& planner_name : planners) {
      const PlannerSpec& spec = cli::planner_for(planner_name, scenario);
      const auto section = scenario.planner.sections.find(planner_name);
      Json section_copy = section == scenario.planner.sections.end() ? Json() : section->second;
      // OMPL's SST extends by one random input: its like-for-like native counterpart does too,
      // unless --sst-extension says otherwise.
      // A run planned with another extension than the scenario's is a variant of it: its key says so.
      std::string variant(kBaseVariant);
      if (planner_name == "sst" && section_copy.is_object()) {
        if (section_copy.value("extension", "select_input") != sst_extension) variant = sst_extension;
        section_copy["extension"] = sst_extension;
      }
      const Json* section_json = section_copy.is_null() ? nullptr : &section_copy;
      std::unique_ptr<Planner> native = spec.build(problem, section_json);
      std::vector<Contender> contenders = {
          {planner_name, "", false,
           [&](std::uint64_t seed) {
             Rng rng(seed);
             return native->plan(problem.start, sampler, rng);
           },
           [&]() -> const Tree& { return native->tree(); }},
      };
      std::unique_ptr<OmplPlanner> ompl;
      std::unique_ptr<OmplSstPlanner> ompl_sst;
      if (planner_name == "rrt") {
        ompl = std::make_unique<OmplPlanner>(problem, OmplOptions{.step_s = scenario.model.step.step_s, .rule = rule});
        contenders.push_back({"ompl-rrt", "rrt", false, [&](std::uint64_t seed) { return ompl->plan(seed, 0.0); },
                              [&]() -> const Tree& { return ompl->tree(); }});
        contenders.push_back({"ompl-rrt-same-draws", "rrt", true,
                              [&](std::uint64_t seed) {
                                Rng rng(seed);
                                return ompl->plan(sampler, rng);
                              },
                              [&]() -> const Tree& { return ompl->tree(); }});
      } else {
        const SstSection sst = sst_section(scenario, section_json);
        if (sst.extension != "random_input")
          std::cerr << scenario.name << ": note: /planner/sst/extension is " << sst.extension
                    << "; OMPL's SST extends by one random input, so sst and ompl-sst differ there too\n";
        ompl_sst = std::make_unique<OmplSstPlanner>(problem, sst.options);
        contenders.push_back({"ompl-sst", "sst", false, [&](std::uint64_t seed) { return ompl_sst->plan(seed); },
                              [&]() -> const Tree& { return ompl_sst->tree(); }});
      }
      const int n = static_cast<int>(contenders.size());
      std::vector<std::vector<Run>> runs(static_cast<std::size_t>(n));
      for (int t = 0; t < trials; ++t) {
        // Query -1: the construction query (records say the same); the seed is the key's own.
        const cli::RunKey reference_key{scenario.name, variant, planner_name, "uniform", -1, t};
        const std::uint64_t seed = run_seed(base_seed, reference_key.identity());
        for (int k = 0; k < n; ++k) {
          const int c = (t + k) % n;
          Run run;
          run.outcome = contenders[c].run(seed);
          cli::RunKey key = reference_key;
          key.planner = contenders[c].name;
          run.row = cli::RunResult{key, seed, scenario.space.dim, problem.start,
                                compute_run_metrics(problem, contenders[c].tree(), run.outcome)};
          runs[c].push_back(std::move(run));
        }
        std::cerr << "\r" << scenario.name << " " << planner_name << ": trial " << t + 1 << "/" << trials << std::flush;
      }
      std::cerr << "\n";
      for (const auto& list : runs)
        for (const Run& r : list) {
          runs_csv += cli::to_csv_line(r.row);
          all_rows.push_back(r.row);
        }

      auto summarise = [](const std::vector<Run>& list) {
        std::vector<const MetricValues*> v;
        for (const Run& r : list) v.push_back(&r.row.metrics);
        return summarise_runs(v);
      };
      auto throughput = [](const std::vector<Run>& list) {
        double iterations = 0.0, time = 0.0;
        for (const Run& r : list) {
          iterations += r.outcome.iterations;
          time += r.outcome.time_s;
        }
        return std::pair{iterations, time};
      };
      const RunsSummary ours = summarise(runs[0]);
      const auto [our_iterations, our_time] = throughput(runs[0]);
      const double our_rate = our_time > 0.0 ? our_iterations / our_time : 0.0;
      for (int c = 0; c < n; ++c) {
        const Contender& who = contenders[c];
        const RunsSummary s = c == 0 ? ours : summarise(runs[c]);
        const auto [iterations, time] = throughput(runs[c]);
        const double rate = time > 0.0 ? iterations / time : 0.0;
        const double ratio = rate > 0.0 ? our_rate / rate : 0.0;
        int same_tree = 0;
        for (int t = 0; t < trials; ++t) same_tree += same_outcome(runs[0][t], runs[c][t]);
        // Independent draws: Newcombe's interval; the same draws pair up by trial (a t interval on
        // the per-trial differences, 0 for equal trees).
        Interval diff = proportion_difference_interval(s.successes, s.runs, ours.successes, ours.runs);
        if (who.same_draws) {
          std::vector<double> paired;
          for (int t = 0; t < trials; ++t)
            paired.push_back(static_cast<double>(runs[c][t].outcome.success) - runs[0][t].outcome.success);
          diff = mean_interval(paired);
        }
        const bool reference = who.reference.empty();
        const Interval& success = s.of("success");
        const Interval& density = s.of("tree_vertices");
        const Interval& cost = s.of("best_cost");
        const bool costed = !std::isnan(cost.estimate);  // no successful run, no cost
        const std::string same = who.same_draws ? std::to_string(same_tree) : "";
        summary_csv << scenario.name << "," << who.name << "," << s.runs << "," << s.successes << ","
                    << fixed(success.estimate, 4) << "," << fixed(success.lower, 4) << "," << fixed(success.upper, 4)
                    << "," << fixed(density.estimate, 1) << "," << fixed(density.lower, 1) << ","
                    << fixed(density.upper, 1) << "," << static_cast<long long>(iterations) << "," << fixed(time, 4)
                    << "," << fixed(rate, 0) << "," << fixed(ratio, 2) << ","
                    << (reference ? ",," : fixed(diff.estimate, 4) + "," + fixed(diff.lower, 4) + "," + fixed(diff.upper, 4))
                    << "," << same << ","
                    << (costed ? fixed(cost.estimate, 4) + "," + fixed(cost.lower, 4) + "," + fixed(cost.upper, 4) : ",,")
                    << "\n";
        md << "| " << scenario.name << " | " << who.name << " | " << fixed(success.estimate, 3) << " ["
           << fixed(success.lower, 3) << ", " << fixed(success.upper, 3) << "] | "
           << (reference ? "—" : fixed(diff.estimate, 3) + " [" + fixed(diff.lower, 3) + ", " + fixed(diff.upper, 3) + "]")
           << " | " << fixed(density.estimate, 0) << " [" << fixed(density.lower, 0) << ", " << fixed(density.upper, 0)
           << "] | "
           << (costed ? fixed(cost.estimate, 4) + " [" + fixed(cost.lower, 4) + ", " + fixed(cost.upper, 4) + "]" : "—")
           << " | "
           << fixed(rate / 1000.0, 1) << "k | " << (reference ? "—" : fixed(ratio, 1) + "×") << " | "
           << (who.same_draws ? same + " / " + std::to_string(trials) : "—") << " |\n";
      }
    }
  }

  OrderedJson manifest;
  manifest["command"] = "rrtbench-ompl compare";
  manifest["arguments"] = argv;
  manifest["ompl_planner"] = planner_name();
  manifest["ompl_sst_planner"] = sst_planner_name();
  manifest["ompl_success_rule"] = success_rule_name(rule);
  manifest["trials"] = trials;
  manifest["seed"] = base_seed;
  manifest["git_commit"] = cli::git_commit();
  manifest["git_dirty"] = cli::git_dirty();
  manifest["machine"] = cli::machine_json();
  const std::filesystem::path dir(out_dir);
  cli::write_file_atomically((dir / "runs.csv").string(), runs_csv);
  cli::write_file_atomically((dir / "summary.csv").string(), summary_csv.str());
  cli::write_file_atomically((dir / "summary.md").string(), md.str());
  cli::write_metrics_description(out_dir);
  cli::write_file_atomically((dir / "manifest.json").string(), manifest.dump(2) + "\n");
  // The same runs as OMPL benchmark logs (runner/ompl_log.h), so OMPL's planners and rrtbench's
  // load into one Planner Arena database beside a reproduce run's DIR/ompl/*.log.
  cli::OmplLogHeader log;
  log.plan = "compare";
  log.commit = cli::git_commit() + (cli::git_dirty() ? " (with uncommitted changes)" : "");
  const OrderedJson machine = cli::machine_json();
  log.host = machine.value("host", "");
  log.cpu = cli::machine_text(machine);
  log.date = cli::iso_utc(std::time(nullptr));
  log.base_seed = base_seed;
  bool time_limited = false;
  for (const cli::RunResult& r : all_rows)
    for (const Scenario& sc : scenarios)
      if (sc.name == r.key.task) {
        log.scenario_hash[{r.key.task, r.key.variant}] = hash_hex(sc.content_hash);
        if (std::isfinite(sc.planner.time_limit_s)) {
          log.time_limit_s[{r.key.task, r.key.variant}] = sc.planner.time_limit_s;
          time_limited = true;
        }
      }
  log.setup = "rrtbench-ompl compare: rrtbench's planners and OMPL's on the scenario's construction query, " +
              std::to_string(trials) + " trials each with U-PDF, the planners alternating in one process. A run stops "
              "as its planner does (RRT at the first solution or the end of the iteration budget, SST after the "
              "whole budget)" +
              (time_limited ? std::string(", or when its scenario's time limit is spent (then its results depend on "
                                          "the machine); no memory limit.")
                            : std::string("; no time or memory limit."));
  for (const cli::RunResult& r : all_rows)
    if (r.key.planner.rfind("ompl", 0) == 0)
      log.implementation[r.key.planner] = r.key.planner.find("sst") != std::string::npos ? sst_planner_name() : planner_name();
  cli::write_ompl_logs(all_rows, log, dir / "ompl", true);
  std::cout << md.str();
  return 0;
}

}  // namespace rrtbench::omplbridge
