// rrtbench: the experiment harness's command line.
#include "core/planning/planner_registry.h"
#include "runner/command_table.h"
#include "runner/commands.h"
#include "runner/sampler_choice.h"

namespace {

using rrtbench::cli::OptionHelp;

std::string planner_names() {
  std::string names;
  for (const auto& [name, spec] : rrtbench::builtin_planners()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

std::vector<OptionHelp> with_samplers(std::vector<OptionHelp> options) {
  const auto sampler = rrtbench::cli::sampler_option_help();
  options.insert(options.begin() + 2, sampler.begin(), sampler.end());  // after --scenario and --planner
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rrtbench::cli;
  const OptionHelp scenario = {"--scenario F", "the scenario file (required)"};
  const OptionHelp planner = {"--planner NAME", "the planner: " + planner_names() + " (default rrt, MSL's RRT); a build with OMPL adds OMPL's (rrtbench list names every one)"};
  const OptionHelp jobs = {"--jobs N", "worker threads; results do not depend on N (default: every hardware thread)"};
  const OptionHelp max_iterations = {"--max-iterations N", "the iteration budget (default: the scenario's planner.max_iterations)"};
  const OptionHelp time_limit = {"--time-limit S",
                                 "also stop a run after S seconds of wall time, results then depending on the machine; "
                                 "none: no limit, also where the scenario sets one (default: the scenario's "
                                 "planner.time_limit_s, usually none)"};
  const CommandTable commands = {
      {"validate",
       {"rrtbench validate FILE...", validate_command,
        "Checks scenario files and prints every problem with its file and JSON pointer; exit 1 when one has any.", {}}},
      {"describe",
       {"rrtbench describe --scenario F", describe_command,
        "Prints the scenario as loaded (world, robot, model, inputs, state space, metric, planner, queries) as JSON.",
        {scenario}}},
      {"list",
       {"rrtbench list", list_command,
        "Prints the registered planners, samplers (what each needs, its parameters), run metrics and learners "
        "(their distribution file sections, how their curves are drawn) as JSON.", {}}},
      {"marginals",
       {"rrtbench marginals --scenario F [--points N] DIST.json", marginals_command,
        "Prints each learner's marginal density of every coordinate of the distribution on a grid over [0, 1] "
        "as JSON (what scripts/plot_distribution.py draws).",
        {scenario, {"--points N", "grid points from 0 to 1 (default 401)"}}}},
      {"plan",
       {"rrtbench plan --scenario F [--planner rrt|sst] --sampler NAME [--distribution DIST.json] "
        "[--draw alias|rejection] [--uniform-mix L] [--start x,y,theta] [--seed N] "
        "[--max-iterations N] [--time-limit S] [--tree-out F.csv] [--edges-out F.csv]",
        plan_command,
        "Plans one run and prints its record as JSON: what was planned and every run metric. A record's seed and "
        "start replay the run exactly.",
        with_samplers({scenario, planner,
                       {"--start x,y,...", "the start state, one number per coordinate (default: the scenario's start)"},
                       {"--seed N", "the run's seed (default 1)"},
                       max_iterations,
                       time_limit,
                       {"--tree-out F.csv", "also write the tree: one row per vertex with its state, parent and input"},
                       {"--edges-out F.csv", "also write the motion inside every edge: 7 states per edge from the model's "
                                             "integration, one row each (vertex, k, state)"}})}},
      {"collect",
       {"rrtbench collect --scenario F --out DIST.json [--seed BASE] [--jobs N]", collect_command,
        "Algorithm 1: collects the set S from the scenario's construction runs and writes the learned "
        "distribution (histograms, kernel bandwidth, Gaussian mixture).",
        {scenario, {"--out DIST.json", "the distribution file to write (required)"},
         {"--seed BASE", "the base seed of the construction runs (default 1)"}, jobs}}},
      {"reproduce",
       {"rrtbench reproduce [--plan F] [--tasks 1,3] [--trials N] [--jobs N] [--seed N] "
        "[--out DIR] [--shard K/N] [--max-runs N] [--time-limit S] [--paper DIR]",
        reproduce_command,
        "Runs an experiment plan (collections, then every run) into a results directory with its tables, claims "
        "and OMPL logs; an interrupted run resumes.",
        {{"--plan F", "the experiment plan (default scenarios/experiments/paper.json)"},
         {"--tasks 1,3", "only these tasks of the plan (default: all)"},
         {"--trials N", "trials per random query for every task (default: the plan's)"},
         jobs,
         {"--seed N", "the base seed (default: the plan's base_seed)"},
         {"--out DIR", "the results directory (default results/latest)"},
         {"--shard K/N", "run only the K-th of N deterministic shards (default 1/1)"},
         {"--max-runs N", "stop after N runs; the same command resumes (default: no limit)"},
         {"--time-limit S", "every run's wall-time limit (not the collections': Algorithm 1 stays the same on every "
                            "machine and shard); the report warns that results then depend on the machine; none: no "
                            "limit (default: each scenario's planner.time_limit_s, usually none)"},
         {"--paper DIR", "the paper's tables and claims (default results/paper)"}}}},
      {"batch",
       {"rrtbench batch --scenario F [--planner rrt|sst] --sampler NAME [--distribution DIST.json] "
        "[--draw alias|rejection] [--uniform-mix L] [--trials N] [--queries N] [--seed BASE] "
        "[--max-iterations N] [--time-limit S] [--jobs N] [--out RUNS.jsonl]",
        batch_command,
        "Plans every random query of a scenario times trials with one planner and sampler and prints a summary; "
        "--out writes every run's record.",
        with_samplers({scenario, planner,
                       {"--trials N", "trials per random query (default 10)"},
                       {"--queries N", "random queries (default: the scenario's random_queries.count)"},
                       {"--seed BASE", "the base seed (default 1)"},
                       max_iterations,
                       time_limit,
                       jobs,
                       {"--out RUNS.jsonl", "write one JSON record a line (default: the summary only)"}})}},
      {"table",
       {"rrtbench table DIR... --out DIR [--paper results/paper]", table_command,
        "Merges results directories (the shards of one configuration, or one directory) and writes the tables "
        "beside the paper's, a manifest and the OMPL logs of all the runs.",
        {{"--out DIR", "the merged results directory (required)"},
         {"--paper DIR", "the paper's tables and claims (default results/paper)"}}}},
      {"export-ompl",
       {"rrtbench export-ompl DIR [--out DIR/ompl]", export_ompl_command,
        "Writes a finished results directory's runs as OMPL benchmark logs, one per task and variant, for "
        "ompl_benchmark_statistics and Planner Arena.",
        {{"--out DIR", "where the logs go (default DIR/ompl)"}}}},
  };
  return dispatch("rrtbench",
                  "rrtbench - kinodynamic RRT experiments (Custom Distribution for Sampling-Based "
                  "Motion Planning)",
                  commands, argc, argv);
}
