// Input an adversarial user would give rrtbench (issue 12): files nested a million levels deep,
// duplicate keys, numbers too big, directories where files belong, plans too large to hold,
// histograms that would make the paper's rejection sampling hang. Each must end in a clear
// message and exit status 1 or 2: never a crash, a sanitizer report, an abort or a hang.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/distribution.h"
#include "runner/runs_csv.h"
#include "shell_run.h"

namespace {

namespace fs = std::filesystem;
using rrtbench::testing::run_rrtbench;
using rrtbench::testing::run_shell;

const std::string kSource = RRTBENCH_SOURCE_DIR;
const std::string kTask1 = kSource + "/scenarios/task1.json";
const std::string kPaper = kSource + "/results/paper";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// A valid-looking distribution header with an array nested `depth` levels deep in "x".
std::string deep_distribution(int depth) {
  return std::string("{\"format\": \"") + rrtbench::kDistributionFormat + "\", \"scenario\": \"task1\", \"x\": " +
         std::string(static_cast<std::size_t>(depth), '[') + std::string(static_cast<std::size_t>(depth), ']') + "}";
}

class HostileInput : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("rrtbench_hostile_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(HostileInput, DeeplyNestedFilesAreRefusedAtTheirPointerWithoutExhaustingStackOrMemory) {
  // 10^6 levels: the recursive comparison in `table` overflowed the stack, and the parser's
  // memory grew with the square of the depth (10^5 levels ended in std::bad_alloc).
  const std::string deep = deep_distribution(1'000'000);
  const std::string message = "/x/0/0/0";
  write(root_ / "deep.json", deep);
  const auto plan = run_rrtbench("plan --scenario " + kTask1 + " --sampler custom --distribution " + (root_ / "deep.json").string());
  EXPECT_EQ(plan.status, 2) << plan.err;
  EXPECT_NE(plan.err.find("nested deeper than 64 levels"), std::string::npos) << plan.err.substr(0, 400);
  EXPECT_NE(plan.err.find(message), std::string::npos) << plan.err.substr(0, 400);

  // Two shards holding the same deep distribution: `table` compared them recursively.
  const std::string header = rrtbench::cli::runs_csv_header();
  for (const char* shard : {"a", "b"}) {
    write(root_ / shard / "distributions" / "task1.json", deep);
    write(root_ / shard / "runs.csv", header);
    write(root_ / shard / "run_config.json", std::string(R"({"shard": ")") + (shard[0] == 'a' ? "1" : "2") + "/2\"}\n");
  }
  const auto table = run_rrtbench("table " + (root_ / "a").string() + " " + (root_ / "b").string() + " --out " +
                                  (root_ / "merged").string() + " --paper " + kPaper);
  EXPECT_EQ(table.status, 2) << table.err.substr(0, 400);
  EXPECT_NE(table.err.find("nested deeper than 64 levels"), std::string::npos) << table.err.substr(0, 400);

  // Scenario and experiment-plan files.
  write(root_ / "deep_scenario.json", "{\"name\": " + std::string(100'000, '[') + std::string(100'000, ']') + "}");
  const auto validate = run_rrtbench("validate " + (root_ / "deep_scenario.json").string());
  EXPECT_EQ(validate.status, 1);
  EXPECT_NE(validate.err.find("/name/0/0"), std::string::npos) << validate.err.substr(0, 400);
  EXPECT_NE(validate.err.find("nested deeper than 64 levels"), std::string::npos) << validate.err.substr(0, 400);
  write(root_ / "deep_plan.json", "{\"tasks\": " + std::string(100'000, '[') + std::string(100'000, ']') + "}");
  const auto reproduce = run_rrtbench("reproduce --plan " + (root_ / "deep_plan.json").string() + " --out " +
                                      (root_ / "out").string() + " --paper " + kPaper);
  EXPECT_EQ(reproduce.status, 2);
  EXPECT_NE(reproduce.err.find("/tasks/0/0"), std::string::npos) << reproduce.err.substr(0, 400);
}

TEST_F(HostileInput, JsonLargerThanAnyRrtbenchFileIsRefusedBeforeItIsParsed) {
  // 100 MB of one long array would take gigabytes as nlohmann values.
  std::string big = "{\"name\": [";
  big.reserve(100'000'000);
  while (big.size() < 100'000'000) big += "0,";
  big += "0]}";
  write(root_ / "big.json", big);
  const auto r = run_rrtbench("validate " + (root_ / "big.json").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("bytes, more than any rrtbench JSON file"), std::string::npos) << r.err;
}

TEST_F(HostileInput, ADistributionWithADuplicateKeyIsRefusedAsScenariosAre) {
  const fs::path dist = root_ / "task1.json";
  ASSERT_EQ(run_rrtbench("collect --scenario " + kTask1 + " --out " + dist.string()).status, 0);
  std::string text = read(dist);
  const auto at = text.find("\"m\":");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "\"m\": 1, ");
  write(dist, text);
  const auto r = run_rrtbench("plan --scenario " + kTask1 + " --sampler custom --distribution " + dist.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/m: duplicate key \"m\""), std::string::npos) << r.err;
}

TEST_F(HostileInput, NumbersTooLargeSaySoInsteadOfNotAnInteger) {
  const auto r = run_rrtbench("plan --scenario " + kTask1 + " --sampler uniform --seed 18446744073709551616");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--seed: 18446744073709551616 is outside [0, 9223372036854775807]"), std::string::npos) << r.err;
}

TEST_F(HostileInput, ADirectoryWhereAFileBelongsIsNamedAsADirectory) {
  fs::create_directories(root_ / "dir.json");
  const std::string dir = (root_ / "dir.json").string();
  for (const std::string& args : {"reproduce --plan " + dir + " --out " + (root_ / "out").string(),
                                  "plan --scenario " + dir + " --sampler uniform",
                                  "plan --scenario " + kTask1 + " --sampler custom --distribution " + dir}) {
    const auto r = run_rrtbench(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(dir + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("is a directory"), std::string::npos) << args << "\n" << r.err;
  }
}

TEST_F(HostileInput, APaperTableThatIsADirectoryOrAPipeIsNamedBeforeAnyRun) {
  // read_csv said "empty file" for a directory and blocked on a FIFO.
  for (const char* kind : {"directory", "fifo"}) {
    const fs::path paper = root_ / (std::string("paper_") + kind);
    fs::create_directories(paper);
    for (const auto& e : fs::directory_iterator(kPaper)) fs::copy(e.path(), paper / e.path().filename());
    fs::remove(paper / "table2.csv");
    if (std::string(kind) == "directory")
      fs::create_directories(paper / "table2.csv");
    else
      ASSERT_EQ(run_shell("mkfifo " + (paper / "table2.csv").string()).status, 0);
    const auto r = run_shell("timeout 20 " + std::string(RRTBENCH_EXE) + " reproduce --tasks 2 --trials 1 --out " +
                             (root_ / "out").string() + " --paper " + paper.string());
    EXPECT_EQ(r.status, 2) << kind;
    EXPECT_NE(r.err.find((paper / "table2.csv").string() + ": is "), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(root_ / "out" / "run_config.json")) << kind;
  }
}

TEST_F(HostileInput, ADeviceOrPipeWhereAFileBelongsIsRefusedWithoutReadingIt) {
  // /dev/zero was read without end; a FIFO blocked the open.
  const fs::path fifo = root_ / "fifo.json";
  ASSERT_EQ(run_shell("mkfifo " + fifo.string()).status, 0);
  for (const std::string& path : {std::string("/dev/zero"), fifo.string()})
    for (const std::string& args : {"validate " + path, "reproduce --plan " + path + " --out " + (root_ / "out").string(),
                                    "plan --scenario " + kTask1 + " --sampler custom --distribution " + path}) {
      const auto r = run_shell("timeout 20 " + std::string(RRTBENCH_EXE) + " " + args);
      EXPECT_TRUE(r.status == 1 || r.status == 2) << args << ": exit " << r.status;
      EXPECT_NE(r.err.find(path + ": "), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("is not a regular file"), std::string::npos) << args << "\n" << r.err;
    }
}

TEST_F(HostileInput, RejectionDrawingThatWouldHangIsRefusedBeforeTheRun) {
  // 1000 joint bins per coordinate (within the documented range): 10^9 cells, so about 10^6
  // proposals per draw; the run took minutes with no word.
  std::string text = read(kTask1);
  const std::string from = "\"joint_bins\": 10}";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "\"joint_bins\": 1000}");
  write(root_ / "task1.json", text);
  const std::string scenario = (root_ / "task1.json").string(), dist = (root_ / "dist.json").string();
  ASSERT_EQ(run_rrtbench("collect --scenario " + scenario + " --out " + dist).status, 0);
  const std::string plan = "plan --scenario " + scenario + " --sampler custom-joint --distribution " + dist + " --draw ";
  const auto r = run_shell("timeout 60 " + std::string(RRTBENCH_EXE) + " " + plan + "rejection");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("proposals per sample on average"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("draw with alias"), std::string::npos) << r.err;
  EXPECT_EQ(run_rrtbench(plan + "alias").status, 0);
}

TEST_F(HostileInput, ScenarioBoundsThatOverflowTheMetricNeverReachThePlanner) {
  // The nearest-vertex index returned -1 and the planner read tree.state[-1].
  std::string text = read(kTask1);
  const std::string from = "\"x_m\": [0.0, 1.8]";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "\"x_m\": [-1e155, 1e155]");
  write(root_ / "huge.json", text);
  const auto r = run_rrtbench("plan --scenario " + (root_ / "huge.json").string() + " --sampler uniform");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/state_bounds: bounds so wide that the kinematic metric overflows"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
