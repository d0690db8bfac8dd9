// libFuzzer target: an experiment plan's text through load_experiment_plan_text, the code path
// load_experiment_plan (`reproduce --plan`) uses, named as a file in scenarios/experiments/ so
// that its scenario paths ("../task1.json") resolve to the repository's scenarios.
#include "runner/experiment_plan.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rrtbench;
  static const std::string path = (fuzz::kSourceDir / "scenarios" / "experiments" / "fuzz.json").string();
  fuzz::expect_input_errors_only(
      [&] { (void)cli::load_experiment_plan_text(fuzz::input_text(data, size), path); });
  return 0;
}
