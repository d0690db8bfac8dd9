// libFuzzer target: a scenario file's text through load_scenario_text, the code path
// load_scenario_file and `rrtbench validate` use. Every input must end in a Scenario or in
// diagnostics; a loaded scenario must also survive build_setup (scenario.h: "a Scenario that
// loaded is safe to build").
#include "core/scenario.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rrtbench;
  const ScenarioLoad load = load_scenario_text(fuzz::input_text(data, size), "fuzz.json");
  if (load.scenario.has_value() != load.diagnostics.empty()) __builtin_trap();
  for (const Diagnostic& d : load.diagnostics) (void)d.str();
  if (load.scenario) fuzz::expect_input_errors_only([&] { (void)build_setup(*load.scenario); });
  return 0;
}
