// What the fuzz targets of tests/fuzz/ found, kept as regressions: every input in
// tests/data/fuzz/READER/ must now end in the error its .expected sidecar names (a substring),
// quickly and without a crash (tests/data/fuzz/README.md says which reader each directory uses).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/distribution_file.h"
#include "core/scenario.h"
#include "runner/experiment_plan.h"
#include "runner/runs_csv.h"

namespace rrtbench {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = RRTBENCH_SOURCE_DIR;
const fs::path kFuzzDir = kSourceDir / "tests" / "data" / "fuzz";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::logic_error("cannot read " + p.string());
  std::ostringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

std::string expected_substring(const fs::path& input) {
  fs::path p = input;
  std::istringstream in(read_text(p.replace_extension(".expected")));
  std::string line;
  if (!std::getline(in, line) || line.empty())
    throw std::logic_error(p.string() + ": expected one line, a substring of the error");
  return line;
}

// What the reader of `dir` says about `input`: its diagnostics or exception text, or "" when it
// accepted the input.
std::string error_of(const std::string& dir, const fs::path& input) {
  const std::string text = read_text(input);
  try {
    if (dir == "scenario") {
      std::string out;
      for (const Diagnostic& d : load_scenario_text(text, input.string()).diagnostics) out += d.str() + "\n";
      return out;
    }
    if (dir == "experiment_plan") {
      (void)cli::load_experiment_plan_text(text, (kSourceDir / "scenarios" / "experiments" / input.filename()).string());
      return "";
    }
    if (dir == "distribution") {
      const ScenarioLoad fixture = load_scenario_file((kSourceDir / "tests" / "fuzz" / "distribution_scenario.json").string());
      if (!fixture.scenario) throw std::logic_error("tests/fuzz/distribution_scenario.json does not load");
      (void)distribution_from_text(text, input.string(), *fixture.scenario);
      return "";
    }
    if (dir == "csv") {
      (void)cli::read_runs_csv(input.string());
      return "";
    }
  } catch (const std::runtime_error& e) {
    return e.what();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  throw std::logic_error("tests/data/fuzz/" + dir + "/: no reader for this directory");
}

TEST(FuzzFindings, EveryInputEndsInItsExpectedError) {
  int inputs = 0;
  for (const auto& d : fs::directory_iterator(kFuzzDir)) {
    if (!d.is_directory()) continue;
    std::vector<fs::path> files;
    for (const auto& f : fs::directory_iterator(d.path()))
      if (f.is_regular_file() && f.path().extension() != ".expected") files.push_back(f.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      SCOPED_TRACE(f.lexically_relative(kSourceDir).string());
      ++inputs;
      const std::string error = error_of(d.path().filename().string(), f);
      const std::string want = expected_substring(f);
      EXPECT_NE(error.find(want), std::string::npos) << "expected an error containing\n  " << want
                                                     << "\ngot\n  " << (error.empty() ? "(accepted)" : error);
    }
  }
  EXPECT_GT(inputs, 0) << "no inputs in " << kFuzzDir;
}

}  // namespace
}  // namespace rrtbench
