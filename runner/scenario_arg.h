#pragma once
// Loading the --scenario file of a command: every diagnostic becomes the usage error's text.
#include <string>

#include "core/scenario.h"
#include "runner/args.h"

namespace rrtbench::cli {

inline Scenario load_scenario_or_throw(const std::string& file) {
  ScenarioLoad load = load_scenario_file(file);
  if (load.scenario) return std::move(*load.scenario);
  throw UsageError(diagnostics_text(load.diagnostics));
}

}  // namespace rrtbench::cli
