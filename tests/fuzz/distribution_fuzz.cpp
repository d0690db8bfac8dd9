// libFuzzer target: a distribution file's text read for scenarios/task1.json (loaded once) by
// distribution_from_text, what load_distribution_file does after reading the file.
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
  fuzz::expect_input_errors_only([&] {
    const Distribution d = distribution_from_text(fuzz::input_text(data, size), "fuzz_distribution.json", task1());
    (void)distribution_to_json(d).dump();  // what `collect` writes must be writable again
  });
  return 0;
}
