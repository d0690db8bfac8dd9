// rrtbench: the experiment harness's command line.
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "runner/args.h"
#include "runner/commands.h"

namespace {

struct Command {
  std::string usage;
  std::function<int(const std::vector<std::string>&)> run;
};

const char* kOverview = "rrtbench - kinodynamic RRT experiments (Custom Distribution for Sampling-Based Motion Planning)";

}  // namespace

int main(int argc, char** argv) {
  using namespace rrtbench::cli;
  const std::map<std::string, Command> commands = {
      {"validate", {"rrtbench validate FILE...", validate_command}},
      {"describe", {"rrtbench describe --scenario F", describe_command}},
      {"plan",
       {"rrtbench plan --scenario F --sampler NAME [--distribution DIST.json] "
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
       {"rrtbench batch --scenario F --sampler NAME [--distribution DIST.json] "
        "[--draw alias|rejection] [--uniform-mix L] [--trials N] [--queries N] [--seed BASE] "
        "[--max-iterations N] [--jobs N] [--out RUNS.jsonl]",
        batch_command}},
      {"table", {"rrtbench table DIR... --out DIR [--paper results/paper]", table_command}},
  };
  auto usage = [&](std::ostream& out) {
    out << kOverview << "\nusage:\n";
    for (const auto& [name, c] : commands) out << "  " << c.usage << "\n";
  };
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    usage(std::cout);
    return 0;
  }
  const auto it = commands.find(name);
  if (it == commands.end()) {
    std::cerr << "rrtbench: unknown command \"" << name << "\"\n";
    usage(std::cerr);
    return 2;
  }
  try {
    return it->second.run(std::vector<std::string>(argv + 2, argv + argc));
  } catch (const UsageError& e) {
    std::cerr << "rrtbench " << name << ": " << e.what() << "\nusage: " << it->second.usage << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rrtbench " << name << ": " << e.what() << "\n";
    return 2;
  }
}
