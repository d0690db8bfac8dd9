// rrtbench-ompl: rrtbench's scenarios planned by OMPL's control::RRT and control::SST, for
// side-by-side checks.
#include <ompl/util/Console.h>

#include "ompl_bridge/ompl_commands.h"
#include "ompl_bridge/ompl_planner.h"
#include "ompl_bridge/ompl_sst_planner.h"
#include "runner/command_table.h"

int main(int argc, char** argv) {
  using namespace rrtbench::omplbridge;
  // OMPL informs about every solve on stderr; its warnings and errors still show.
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const rrtbench::cli::CommandTable commands = {
      {"plan",
       {"rrtbench-ompl plan --scenario F --sampler uniform|NAME [--sampling ompl|rrtbench] "
        "[--success-rule msl_nearest_vertex|any_vertex_within_tolerance] [--start x,y,theta] "
        "[--seed N] [--max-iterations N] [--time-limit S] [--tree-out F.csv] "
        "[--distribution DIST.json --draw alias|rejection --uniform-mix L, with --sampling rrtbench] "
        "[--planner rrt|sst; sst: OMPL's SST with --sampler uniform, its own draws, /planner/sst's radii]",
        plan_command,
        "Plans one run with OMPL's planner (ompl-rrt, ompl-rrt-same-draws or ompl-sst, as rrtbench plan --planner "
        "would) on an rrtbench scenario and prints the same JSON record as rrtbench plan.",
        {{"--scenario F", "the scenario file (required)"},
         {"--sampler NAME", "uniform; with --sampling rrtbench any rrtbench sampler (required)"},
         {"--sampling ompl|rrtbench", "OMPL's own sampler and RNG, or rrtbench's sampler and RNG (then OMPL grows "
                                      "rrtbench's tree exactly) (default ompl)"},
         {"--success-rule RULE", "msl_nearest_vertex (the paper's) or any_vertex_within_tolerance (default: the "
                                 "planner's; refused with --planner sst)"},
         {"--planner rrt|sst", "OMPL's control::RRT or control::SST (default rrt)"},
         {"--start x,y,...", "the start state (default: the scenario's start)"},
         {"--seed N", "the run's seed (default 1)"},
         {"--max-iterations N", "the iteration budget (default: the scenario's planner.max_iterations)"},
         {"--time-limit S", "also stop after S seconds of wall time, in OMPL's termination condition; none: no limit "
                            "(default: the scenario's planner.time_limit_s, usually none)"},
         {"--tree-out F.csv", "also write the tree"},
         {"--distribution DIST.json, --draw, --uniform-mix", "rrtbench's learned samplers, with --sampling rrtbench"}}}},
      {"compare",
       {"rrtbench-ompl compare SCENARIO.json... --out DIR [--trials N] [--seed BASE] "
        "[--max-iterations N] [--success-rule msl_nearest_vertex|any_vertex_within_tolerance] "
        "[--planners rrt,sst] [--sst-extension random_input|select_input]",
        compare_command,
        "rrtbench and OMPL side by side on every scenario's construction query (U-PDF), alternating in one "
        "process; writes summary.md, summary.csv, runs.csv, metrics.json, manifest.json and ompl/ (OMPL benchmark "
        "logs) into --out.",
        {{"--out DIR", "the output directory (required)"},
         {"--trials N", "runs per scenario and planner (default 100)"},
         {"--seed BASE", "the base seed (default 1)"},
         {"--max-iterations N", "the iteration budget (default: each scenario's)"},
         {"--success-rule RULE", "the OMPL RRT contenders' goal test: msl_nearest_vertex or "
                                 "any_vertex_within_tolerance (default msl_nearest_vertex; not used by sst)"},
         {"--planners rrt,sst", "the planners compared (default rrt)"},
         {"--sst-extension EXT", "OMPL SST's extension: random_input or select_input (default random_input)"}}}},
  };
  return rrtbench::cli::dispatch("rrtbench-ompl",
                                 "rrtbench-ompl - rrtbench's scenarios planned by " + planner_name() + " and " +
                                     sst_planner_name(),
                                 commands, argc, argv);
}
