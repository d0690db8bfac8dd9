// libFuzzer target: a distribution file's text read for scenarios/task1.json (loaded once), as
// load_distribution_file does after reading the file: parse_json, then distribution_from_json.
// Seed with a distribution collected for task 1 (results/distributions/task1.json), whose
// scenario hash lets mutations get past the identity check.
#include <cstdlib>

#include "core/distribution_file.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

const rrtbench::Scenario& task1() {
  static const rrtbench::Scenario s = [] {
    rrtbench::ScenarioLoad load =
        rrtbench::load_scenario_file((rrtbench::fuzz::kSourceDir / "scenarios" / "task1.json").string());
    if (!load.scenario) std::abort();  // the fixture itself is broken: not a finding
    return std::move(*load.scenario);
  }();
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rrtbench;
  const Scenario& scenario = task1();
  const std::string file = "fuzz_distribution.json";
  Diagnostics diags;
  const auto j = parse_json(fuzz::input_text(data, size), file, diags);
  // Text that is not JSON must say why. (A duplicate key gives JSON and a diagnostic, which
  // load_distribution_file ignores: issue 12, defect 13, being fixed.)
  if (!j && diags.empty()) __builtin_trap();
  if (!j) return 0;
  fuzz::expect_input_errors_only([&] {
    const Distribution d = distribution_from_json(*j, file, scenario);
    (void)distribution_to_json(d).dump();  // what `collect` writes must be writable again
  });
  return 0;
}
