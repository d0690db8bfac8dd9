// rrtbench-ompl compare: per scenario and trial, with the U-PDF sampler, three runs in one
// process, their order rotating from trial to trial so neither planner always runs on a warmer
// cache:
//   rrtbench         rrtbench's Rrt, x_rand from the run's rrtbench Rng;
//   ompl             control::RRT with OMPL's own uniform sampler, seeded from the same seed (an
//                    independent stream: the success rates are compared statistically);
//   ompl-same-draws  control::RRT drawing rrtbench's x_rand from the same Rng (the same work
//                    as rrtbench's run: its tree must be rrtbench's, and it is checked).
// --success-rule sets the OMPL runs' goal test (rrtbench's is always msl_nearest_vertex; with
// any_vertex_within_tolerance, "same tree" counts the runs whose outcome the rule left alone).
// Writes DIR/runs.csv (one row per run), DIR/summary.csv and DIR/summary.md (per scenario and
// planner: success with its Wilson 95% interval and its difference from rrtbench's with a 95%
// interval, tree density with its 95% interval, iterations per second over all runs, and
// rrtbench's throughput over each), and DIR/manifest.json.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "core/rrt.h"
#include "core/samplers/uniform_sampler.h"
#include "core/seeding.h"
#include "core/stats.h"
#include "ompl_bridge/ompl_commands.h"
#include "ompl_bridge/ompl_planner.h"
#include "runner/args.h"
#include "runner/atomic_file.h"
#include "runner/provenance.h"
#include "runner/scenario_arg.h"

namespace rrtbench::omplbridge {
namespace {

enum Planner { kRrtbench, kOmpl, kOmplSameDraws, kPlannerCount };
constexpr const char* kPlannerNames[kPlannerCount] = {"rrtbench", "ompl", "ompl-same-draws"};

struct Run {
  int trial = 0;
  std::uint64_t seed = 0;
  PlanResult result;
};

/// The outcome fields two runs growing the same tree share (time excluded).
bool same_outcome(const PlanResult& a, const PlanResult& b) {
  return a.success == b.success && a.iterations == b.iterations &&
         a.tree_vertices == b.tree_vertices && a.goal_vertex == b.goal_vertex &&
         a.goal_distance == b.goal_distance && a.collision_checks == b.collision_checks &&
         a.path_vertices == b.path_vertices && a.path_length_m == b.path_length_m;
}

struct Summary {
  int runs = 0;
  Interval success;
  int successes = 0;
  Interval tree_density;
  std::int64_t iterations = 0;
  double time_s = 0.0;
  double iterations_per_s() const { return time_s > 0.0 ? iterations / time_s : 0.0; }
};

Summary summarise(const std::vector<Run>& runs) {
  Summary s;
  s.runs = static_cast<int>(runs.size());
  std::vector<double> density;
  for (const Run& r : runs) {
    s.successes += r.result.success ? 1 : 0;
    density.push_back(r.result.tree_vertices);
    s.iterations += r.result.iterations;
    s.time_s += r.result.time_s;
  }
  s.success = wilson_interval(s.successes, s.runs);
  s.tree_density = mean_interval(density);
  return s;
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

int compare_command(const std::vector<std::string>& argv) {
  using cli::UsageError;
  const cli::Args args(argv, {"out", "trials", "seed", "max-iterations", "success-rule"});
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
  std::vector<Scenario> scenarios;
  for (const std::string& file : args.positional()) scenarios.push_back(cli::load_scenario_or_throw(file));
  std::filesystem::create_directories(out_dir);

  std::ostringstream runs_csv, summary_csv, md;
  runs_csv.precision(17);
  runs_csv << "scenario,trial,seed,planner,success,iterations,tree_vertices,collision_checks,"
              "path_vertices,goal_distance,time_s\n";
  summary_csv << "scenario,planner,runs,successes,success_rate,success_lo,success_hi,"
                 "tree_density,tree_density_lo,tree_density_hi,iterations,time_s,iterations_per_s,"
                 "rrtbench_speed_ratio,success_minus_rrtbench,success_minus_rrtbench_lo,"
                 "success_minus_rrtbench_hi,same_tree_runs\n";
  md << "| scenario | planner | success (95% CI) | success − rrtbench's (95% CI) | "
        "tree density (95% CI) | iterations/s | rrtbench's speed over it | same tree as rrtbench |\n"
        "|---|---|---|---|---|---|---|---|\n";

  for (Scenario& scenario : scenarios) {
    if (max_iterations) scenario.planner.max_iterations = *max_iterations;
    const ScenarioSetup setup = build_setup(scenario);
    const Problem problem = setup.problem(scenario);
    Rrt rrt(problem);
    OmplPlanner ompl(problem, OmplOptions{.step_s = scenario.model.step.step_s,
                                          .rule = rule,
                                          .record_tree = false});
    UniformSampler sampler(scenario.space);
    std::vector<Run> runs[kPlannerCount];
    int same_tree = 0;
    for (int t = 0; t < trials; ++t) {
      const std::uint64_t seed = run_seed(base_seed, scenario.name, "uniform", 0, static_cast<std::uint64_t>(t));
      for (int k = 0; k < kPlannerCount; ++k) {
        const int planner = (t + k) % kPlannerCount;
        Rng rng(seed);
        PlanResult r = planner == kRrtbench ? rrt.plan(sampler, rng)
                       : planner == kOmpl   ? ompl.plan(seed, 0.0)
                                            : ompl.plan(sampler, rng);
        runs[planner].push_back({t, seed, std::move(r)});
      }
      if (same_outcome(runs[kRrtbench].back().result, runs[kOmplSameDraws].back().result)) ++same_tree;
      std::cerr << "\r" << scenario.name << ": trial " << t + 1 << "/" << trials << std::flush;
    }
    std::cerr << "\n";
    for (int p = 0; p < kPlannerCount; ++p)
      for (const Run& r : runs[p])
        runs_csv << scenario.name << "," << r.trial << "," << r.seed << "," << kPlannerNames[p] << ","
                 << (r.result.success ? 1 : 0) << "," << r.result.iterations << ","
                 << r.result.tree_vertices << "," << r.result.collision_checks << ","
                 << r.result.path_vertices << "," << r.result.goal_distance << "," << r.result.time_s << "\n";
    const Summary ours = summarise(runs[kRrtbench]);
    for (int p = 0; p < kPlannerCount; ++p) {
      const Summary s = p == kRrtbench ? ours : summarise(runs[p]);
      const double ratio = s.iterations_per_s() > 0.0 ? ours.iterations_per_s() / s.iterations_per_s() : 0.0;
      const std::string same = p == kOmplSameDraws ? std::to_string(same_tree) : "";
      // OMPL's own draws are independent of ours (Newcombe's interval); with the same draws the
      // runs pair up by trial (a t interval on the per-trial differences, 0 for equal trees).
      Interval diff = proportion_difference_interval(s.successes, s.runs, ours.successes, ours.runs);
      if (p == kOmplSameDraws) {
        std::vector<double> paired;
        for (std::size_t k = 0; k < runs[p].size(); ++k)
          paired.push_back(static_cast<double>(runs[p][k].result.success) - runs[kRrtbench][k].result.success);
        diff = mean_interval(paired);
      }
      summary_csv << scenario.name << "," << kPlannerNames[p] << "," << s.runs << "," << s.successes << ","
                  << fixed(s.success.estimate, 4) << "," << fixed(s.success.lower, 4) << ","
                  << fixed(s.success.upper, 4) << "," << fixed(s.tree_density.estimate, 1) << ","
                  << fixed(s.tree_density.lower, 1) << "," << fixed(s.tree_density.upper, 1) << ","
                  << s.iterations << "," << fixed(s.time_s, 4) << "," << fixed(s.iterations_per_s(), 0)
                  << "," << fixed(ratio, 2) << ","
                  << (p == kRrtbench ? ",," : fixed(diff.estimate, 4) + "," + fixed(diff.lower, 4) + "," +
                                                  fixed(diff.upper, 4))
                  << "," << same << "\n";
      md << "| " << scenario.name << " | " << kPlannerNames[p] << " | " << fixed(s.success.estimate, 3)
         << " [" << fixed(s.success.lower, 3) << ", " << fixed(s.success.upper, 3) << "] | "
         << (p == kRrtbench ? "—"
                            : fixed(diff.estimate, 3) + " [" + fixed(diff.lower, 3) + ", " +
                                  fixed(diff.upper, 3) + "]")
         << " | " << fixed(s.tree_density.estimate, 0) << " [" << fixed(s.tree_density.lower, 0) << ", "
         << fixed(s.tree_density.upper, 0) << "] | " << fixed(s.iterations_per_s() / 1000.0, 1) << "k | "
         << (p == kRrtbench ? "—" : fixed(ratio, 1) + "×") << " | "
         << (p == kOmplSameDraws ? same + " / " + std::to_string(trials) : "—") << " |\n";
    }
  }

  OrderedJson manifest;
  manifest["command"] = "rrtbench-ompl compare";
  manifest["arguments"] = argv;
  manifest["ompl_planner"] = planner_name();
  manifest["ompl_success_rule"] = success_rule_name(rule);
  manifest["trials"] = trials;
  manifest["seed"] = base_seed;
  manifest["git_commit"] = cli::git_commit();
  manifest["git_dirty"] = cli::git_dirty();
  manifest["machine"] = cli::machine_json();
  const std::filesystem::path dir(out_dir);
  cli::write_file_atomically((dir / "runs.csv").string(), runs_csv.str());
  cli::write_file_atomically((dir / "summary.csv").string(), summary_csv.str());
  cli::write_file_atomically((dir / "summary.md").string(), md.str());
  cli::write_file_atomically((dir / "manifest.json").string(), manifest.dump(2) + "\n");
  std::cout << md.str();
  return 0;
}

}  // namespace rrtbench::omplbridge
