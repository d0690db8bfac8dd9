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
       {"rrtbench-ompl plan --scenario F --sampler uniform|goal-bias [--sampling ompl|rrtbench] "
        "[--success-rule msl_nearest_vertex|any_vertex_within_tolerance] [--start x,y,theta] "
        "[--seed N] [--max-iterations N] [--tree-out F.csv] "
        "[--distribution DIST.json --draw alias|rejection --uniform-mix L, with --sampling rrtbench] "
        "[--planner rrt|sst; sst: OMPL's SST with --sampler uniform, its own draws, /planner/sst's radii]",
        plan_command}},
      {"compare",
       {"rrtbench-ompl compare SCENARIO.json... --out DIR [--trials N] [--seed BASE] "
        "[--max-iterations N] [--success-rule msl_nearest_vertex|any_vertex_within_tolerance] "
        "[--planners rrt,sst] [--sst-extension random_input|select_input]",
        compare_command}},
  };
  return rrtbench::cli::dispatch("rrtbench-ompl",
                                 "rrtbench-ompl - rrtbench's scenarios planned by " + planner_name() + " and " +
                                     sst_planner_name(),
                                 commands, argc, argv);
}
