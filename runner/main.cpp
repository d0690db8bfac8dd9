// rrtbench: the experiment harness's command line.
#include "runner/command_table.h"
#include "runner/commands.h"

int main(int argc, char** argv) {
  using namespace rrtbench::cli;
  const CommandTable commands = {
      {"validate", {"rrtbench validate FILE...", validate_command}},
      {"describe", {"rrtbench describe --scenario F", describe_command}},
      {"list", {"rrtbench list", list_command}},
      {"plan",
       {"rrtbench plan --scenario F [--planner rrt|sst] --sampler NAME [--distribution DIST.json] "
        "[--draw alias|rejection] [--uniform-mix L] [--start x,y,theta] [--seed N] "
        "[--max-iterations N] [--tree-out F.csv]",
        plan_command}},
      {"collect",
       {"rrtbench collect --scenario F --out DIST.json [--seed BASE] [--jobs N]", collect_command}},
      {"reproduce",
       {"rrtbench reproduce [--plan F] [--tasks 1,3] [--trials N] [--jobs N] [--seed N] "
        "[--out DIR] [--shard K/N] [--max-runs N] [--paper DIR]",
        reproduce_command}},
      {"batch",
       {"rrtbench batch --scenario F [--planner rrt|sst] --sampler NAME [--distribution DIST.json] "
        "[--draw alias|rejection] [--uniform-mix L] [--trials N] [--queries N] [--seed BASE] "
        "[--max-iterations N] [--jobs N] [--out RUNS.jsonl]",
        batch_command}},
      {"table", {"rrtbench table DIR... --out DIR [--paper results/paper]", table_command}},
      {"export-ompl", {"rrtbench export-ompl DIR [--out DIR/ompl]", export_ompl_command}},
  };
  return dispatch("rrtbench",
                  "rrtbench - kinodynamic RRT experiments (Custom Distribution for Sampling-Based "
                  "Motion Planning)",
                  commands, argc, argv);
}
