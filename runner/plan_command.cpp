// rrtbench plan: one run, its record as JSON on stdout, its tree and edges as CSV when asked.
#include <iostream>

#include "runner/args.h"
#include "runner/commands.h"
#include "runner/engine/sinks.h"
#include "runner/plan_request.h"

namespace rrtbench::cli {

int plan_command(const std::vector<std::string>& argv) {
  std::vector<std::string> flags = plan_request_flags();
  flags.push_back("tree-out");
  flags.push_back("edges-out");
  const Args args(argv, flags);
  no_positional(args);
  const PlanRequest request(args);
  RunEngine engine({request.unit()}, 1);
  TreeFilesSink trees(args.get("tree-out"), args.get("edges-out"));
  const std::vector<RunResult> results = engine.run({request.run()}, {&trees});
  std::cout << result_to_json(results.front(), request.scenario().space).dump() << "\n";
  return 0;
}

}  // namespace rrtbench::cli
