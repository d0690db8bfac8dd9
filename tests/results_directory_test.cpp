// The results directory of `rrtbench reproduce` under the accidents a cluster and a careless user
// bring: a journal cut off, damaged, edited on Windows or replaced by a directory; a full disk;
// two processes on one directory; a new configuration over old results; an empty --out; a
// scenario edited between a kill and the resume. Nothing finished is lost, nothing is mixed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "shell_run.h"

namespace {

namespace fs = std::filesystem;

const std::string kExe = RRTBENCH_EXE;
const std::string kSource = RRTBENCH_SOURCE_DIR;

using Result = rrtbench::testing::ShellRun;

Result sh(const std::string& cmd) { return rrtbench::testing::run_shell(cmd); }

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

class ResultsDirectory : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("rrtbench_results_dir_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    // The fixture scenario copied here, so a test may edit it; 2 queries x 4 trials: 8 runs of
    // about 240 bytes each in runs.csv, well under a second.
    fs::copy_file(kSource + "/tests/data/good/fixture.json", root_ / "scenario.json");
    write(root_ / "plan.json", R"({"name": "tiny", "base_seed": 1, "trials": 4, "draw": "alias", "tasks": [)"
                               R"({"task": 1, "scenario": ")" + (root_ / "scenario.json").string() +
                                   R"(", "queries": 2, "samplers": ["uniform"]}]})");
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string run(const std::string& dir, const std::string& extra = "") const {
    return kExe + " reproduce --plan " + (root_ / "plan.json").string() + " --paper " + kSource +
           "/results/paper --jobs 1 --out " + (root_ / dir).string() + " " + extra;
  }
  fs::path root_;
};

TEST_F(ResultsDirectory, AnEmptyPathIsAUsageErrorNamingTheOptionAndWritesNothing) {
  const fs::path cwd = root_ / "cwd";
  fs::create_directories(cwd);
  struct Case {
    std::string args, option;
  };
  const std::string scenario = (root_ / "scenario.json").string();
  for (const Case& c : {Case{"reproduce --plan " + (root_ / "plan.json").string() + " --out ''", "--out"},
                        Case{"reproduce --plan '' --out " + (root_ / "o").string(), "--plan"},
                        Case{"table " + root_.string() + " --out ''", "--out"},
                        Case{"table " + root_.string() + " --out " + (root_ / "o").string() + " --paper ''", "--paper"},
                        Case{"collect --scenario " + scenario + " --out ''", "--out"},
                        Case{"batch --scenario " + scenario + " --sampler uniform --trials 1 --queries 1 --out ''", "--out"},
                        Case{"plan --scenario '' --sampler uniform", "--scenario"}}) {
    const Result r = sh("cd " + cwd.string() + " && " + kExe + " " + c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find("option " + c.option + " needs a non-empty value"), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(r.err.find("Invalid argument"), std::string::npos) << c.args << ": " << r.err;
    EXPECT_TRUE(fs::is_empty(cwd)) << c.args;
    EXPECT_FALSE(fs::exists(root_ / "o")) << c.args;
  }
}

}  // namespace
