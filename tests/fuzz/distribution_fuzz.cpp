// libFuzzer target: a distribution file's text read by distribution_from_text (what
// load_distribution_file does after reading the file) for tests/fuzz/distribution_scenario.json,
// task 1 with a collection of 2 tests, loaded once. Seeded with tests/fuzz/distribution_seed.json,
// collected for it (`rrtbench collect --scenario tests/fuzz/distribution_scenario.json --seed 2`):
// 159 samples, 21 kB, so each input is checked about 5x faster than against task 1's 100 kB
// distribution, and its scenario hash lets mutations get past the identity check.
#include <cstdlib>

#include "core/distribution_file.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

const rrtbench::Scenario& fuzz_scenario() {
  static const rrtbench::Scenario s = [] {
    rrtbench::ScenarioLoad load =
        rrtbench::load_scenario_file((rrtbench::fuzz::kSourceDir / "tests" / "fuzz" / "distribution_scenario.json").string());
    if (!load.scenario) std::abort();  // the fixture itself is broken: not a finding
    return std::move(*load.scenario);
  }();
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rrtbench;
  fuzz::expect_input_errors_only([&] {
    const Distribution d = distribution_from_text(fuzz::input_text(data, size), "fuzz_distribution.json", fuzz_scenario());
    (void)distribution_to_json(d).dump();  // what `collect` writes must be writable again
  });
  return 0;
}
