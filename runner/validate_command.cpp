#include <iostream>

#include "core/scenario.h"
#include "runner/args.h"
#include "runner/commands.h"

namespace rrtbench::cli {

// Exit 0 when every file is valid, 1 with one line per problem otherwise.
int validate_command(const std::vector<std::string>& argv) {
  const Args args(argv, {});
  if (args.positional().empty()) throw UsageError("validate needs at least one scenario file");
  bool all_valid = true;
  for (const std::string& file : args.positional()) {
    const ScenarioLoad load = load_scenario_file(file);
    for (const Diagnostic& d : load.diagnostics) std::cerr << d.str() << "\n";
    if (load.scenario)
      std::cout << file << ": ok\n";
    else
      all_valid = false;
  }
  return all_valid ? 0 : 1;
}

}  // namespace rrtbench::cli
