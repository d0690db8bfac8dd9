// The rrtbench executable as a researcher calls it: records, replay, errors, tree output.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "shell_run.h"
#include "test_support.h"

namespace {

using CliRun = rrtbench::testing::ShellRun;

CliRun run(const std::string& args) { return rrtbench::testing::run_rrtbench(args); }

const std::string kTask1 = std::string(RRTBENCH_SOURCE_DIR) + "/scenarios/task1.json";

std::string without_time_fields(const std::string& record) {
  static const std::regex time_field(R"re(,"(time_s|iterations_per_s)":[0-9.eE+-]+)re");
  return std::regex_replace(record, time_field, "");
}

TEST(Cli, SameArgumentsGiveByteIdenticalRecordsApartFromTime) {
  const std::string args = "plan --scenario " + kTask1 + " --sampler goal-bias --seed 17";
  const CliRun a = run(args), b = run(args);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(without_time_fields(a.out), without_time_fields(b.out));
  EXPECT_NE(without_time_fields(a.out), a.out);  // the time fields were there to strip
  const CliRun c = run("plan --scenario " + kTask1 + " --sampler goal-bias --seed 18");
  EXPECT_NE(without_time_fields(a.out), without_time_fields(c.out));
}

TEST(Cli, RecordHasEveryResultField) {
  const CliRun r = run("plan --scenario " + kTask1 + " --sampler uniform --seed 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"scenario", "sampler", "seed", "start", "goal", "success", "iterations", "tree_vertices",
                          "added_vertices", "connectivity", "path_vertices", "path_length_m", "collision_checks",
                          "time_s", "success_rule"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["scenario"], "task1");
  EXPECT_EQ(j["sampler"], "uniform");
  EXPECT_EQ(j["seed"], 2);
  EXPECT_EQ(j["tree_vertices"].get<int>(), j["added_vertices"].get<int>() + 1);
  EXPECT_EQ(j["start"]["x_m"], 0.25);  // the construction query's start by default
}

TEST(Cli, StartAndSeedReplayARun) {
  const CliRun a = run("plan --scenario " + kTask1 + " --sampler uniform --seed 5 --start 0.2,0.35,0.1");
  ASSERT_EQ(a.status, 0) << a.err;
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j["start"]["x_m"], 0.2);
  EXPECT_EQ(j["start"]["theta_rad"], 0.1);
  const CliRun b = run("plan --seed 5 --start=0.2,0.35,0.1 --sampler uniform --scenario " + kTask1);
  EXPECT_EQ(without_time_fields(a.out), without_time_fields(b.out));
}

TEST(Cli, MaxIterationsOverridesTheScenario) {
  const CliRun r = run("plan --scenario " + kTask1 + " --sampler uniform --max-iterations 25");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["iterations"], 25);
}

TEST(Cli, TimeLimitIsRecordedAndATimedOutRunReplaysFromItsIterations) {
  const CliRun plain = run("plan --scenario " + kTask1 + " --sampler uniform --seed 4");
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("time_limit_s"));  // none: the records stay as they were
  const CliRun cut = run("plan --scenario " + kTask1 + " --sampler uniform --seed 4 --time-limit 1e-9");
  ASSERT_EQ(cut.status, 0) << cut.err;
  const auto j = nlohmann::json::parse(cut.out);
  EXPECT_EQ(j["time_limit_s"], 1e-9);
  EXPECT_EQ(j["timed_out"], true);
  EXPECT_EQ(j["success"], false);
  EXPECT_EQ(j["iterations"], 0);
  // A scenario's own limit, removed from the command line for the replay.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("rrtbench_limit_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string text = rrtbench::testing::read_source_file("scenarios/task1.json");
  const std::string key = "\"max_iterations\":";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), "\"time_limit_s\": 1e-9, " + key);
  const std::string limited_scenario = (dir / "task1.json").string();
  std::ofstream(limited_scenario) << text;
  const CliRun own = run("plan --scenario " + limited_scenario + " --sampler uniform --seed 4");
  ASSERT_EQ(own.status, 0) << own.err;
  EXPECT_EQ(nlohmann::json::parse(own.out)["timed_out"], true);
  const CliRun removed = run("plan --scenario " + limited_scenario + " --sampler uniform --seed 4 --time-limit none");
  ASSERT_EQ(removed.status, 0) << removed.err;
  const auto r = nlohmann::json::parse(removed.out);
  EXPECT_FALSE(r.contains("time_limit_s"));
  EXPECT_EQ(r["iterations"], nlohmann::json::parse(plain.out)["iterations"]);
  std::filesystem::remove_all(dir);
}

TEST(Cli, TreeOutWritesEveryVertexAndMarksThePath) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("rrtbench_tree_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string csv = (dir / "tree.csv").string();
  const CliRun r = run("plan --scenario " + kTask1 + " --sampler uniform --seed 2 --tree-out " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "id,parent,input,on_path,removed,x_m,y_m,theta_rad,sample_x_m,sample_y_m,sample_theta_rad");
  int rows = 0, on_path = 0;
  while (std::getline(in, line)) {
    ++rows;
    const auto c1 = line.find(','), c2 = line.find(',', c1 + 1), c3 = line.find(',', c2 + 1);
    on_path += line.substr(c3 + 1, 1) == "1";
    if (rows == 1) {
      EXPECT_EQ(line.substr(0, c2), "0,-1");  // the root has no parent
    }
  }
  EXPECT_EQ(rows, j["tree_vertices"].get<int>());
  EXPECT_EQ(on_path, j["path_vertices"].get<int>());
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);  // no temporary left behind
  std::filesystem::remove_all(dir);
}

// --edges-out: 7 states inside every edge, in vertex order, each farther from the parent and
// nearer the child than the one before, within one planner step of both (task 1's fastest input
// moves 0.05 m/s x 0.4 s = 0.02 m).
TEST(Cli, EdgesOutWritesTheMotionInsideEveryEdge) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("rrtbench_edges_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string tree_file = (dir / "tree.csv").string(), edges_file = (dir / "edges.csv").string();
  const CliRun r = run("plan --scenario " + kTask1 + " --sampler uniform --seed 2 --tree-out " + tree_file +
                       " --edges-out " + edges_file);
  ASSERT_EQ(r.status, 0) << r.err;
  const int vertices = nlohmann::json::parse(r.out)["tree_vertices"].get<int>();
  auto rows_of = [](const std::string& file) {
    std::ifstream in(file);
    std::vector<std::vector<double>> rows;
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::vector<double> row;
      std::stringstream fields(line);
      for (std::string f; std::getline(fields, f, ',');) row.push_back(std::stod(f));
      rows.push_back(row);
    }
    return rows;
  };
  const auto tree = rows_of(tree_file), edges = rows_of(edges_file);
  ASSERT_EQ(static_cast<int>(tree.size()), vertices);
  ASSERT_EQ(edges.size(), static_cast<std::size_t>(7 * (vertices - 1)));
  for (int v = 1; v < vertices; ++v) {
    const auto& child = tree[static_cast<std::size_t>(v)];
    const auto& parent = tree[static_cast<std::size_t>(child[1])];
    double last_from_parent = 0.0, last_to_child = 1.0;
    for (int k = 1; k <= 7; ++k) {
      const auto& e = edges[static_cast<std::size_t>(7 * (v - 1) + k - 1)];
      ASSERT_EQ(e[0], v);
      ASSERT_EQ(e[1], k);
      const double from_parent = std::hypot(e[2] - parent[5], e[3] - parent[6]);
      const double to_child = std::hypot(e[2] - child[5], e[3] - child[6]);
      EXPECT_GT(from_parent, last_from_parent) << "vertex " << v << " k " << k;
      EXPECT_LT(to_child, last_to_child) << "vertex " << v << " k " << k;
      EXPECT_LE(from_parent + to_child, 0.02 + 1e-9) << "vertex " << v << " k " << k;
      last_from_parent = from_parent;
      last_to_child = to_child;
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(Cli, BadArgumentsExitTwoWithAClearMessage) {
  const std::string base = "plan --scenario " + kTask1;
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {Case{base + " --sampler bogus", "unknown sampler \"bogus\" (known: custom, custom-joint, gmm, goal-bias, halton, kde, uniform)"},
                        Case{base + " --sampler uniform --seed abc", "--seed: \"abc\" is not an integer"},
                        Case{base + " --sampler uniform --seed -3", "--seed: -3 is outside"},
                        Case{base + " --sampler uniform --start 1,2", "--start: expected 3 comma-separated numbers, got 2"},
                        Case{base + " --sampler uniform --start 1,x,2", "--start: \"x\" is not a finite number"},
                        Case{base + " --sampler uniform --start 0,0,0", "--start: the state is outside the bounds or in collision"},
                        Case{base + " --sampler uniform --max-iterations 1.5", "--max-iterations: \"1.5\" is not an integer"},
                        Case{base + " --sampler uniform --time-limit 0", "--time-limit: \"0\" is not a positive number of seconds"},
                        Case{base + " --sampler uniform --time-limit inf", "--time-limit: \"inf\" is not a finite number"},
                        Case{base + " --sampler uniform --bogus 1", "unknown option --bogus"},
                        Case{base, "missing required option --sampler"},
                        Case{"plan --scenario /nonexistent.json --sampler uniform", "/nonexistent.json: /: cannot open file"},
                        Case{"frobnicate", "unknown command \"frobnicate\""}}) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
}

}  // namespace

namespace {

TEST(Cli, BatchRecordsDoNotDependOnTheNumberOfThreads) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("rrtbench_batch_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto records = [&](int jobs) {
    const std::string out = (dir / ("runs" + std::to_string(jobs) + ".jsonl")).string();
    const CliRun r = run("batch --scenario " + kTask1 + " --sampler goal-bias --queries 3 --trials 2 --max-iterations 2000 --jobs " +
                         std::to_string(jobs) + " --out " + out);
    EXPECT_EQ(r.status, 0) << r.err;
    std::ifstream in(out);
    std::string line, all;
    int n = 0;
    while (std::getline(in, line)) {
      all += without_time_fields(line) + "\n";
      ++n;
    }
    EXPECT_EQ(n, 6);
    return std::pair{all, without_time_fields(r.out)};
  };
  const auto one = records(1), two = records(2);
  EXPECT_EQ(one.first, two.first);
  EXPECT_EQ(one.second, two.second);
  // Each record replays alone with `plan`: its seed and start give the same result.
  std::ifstream in(dir / "runs2.jsonl");
  for (std::string line; std::getline(in, line);) {
    auto rec = nlohmann::json::parse(line);
    const auto& st = rec["start"];
    const std::string start = st["x_m"].dump() + "," + st["y_m"].dump() + "," + st["theta_rad"].dump();
    const CliRun replay = run("plan --scenario " + kTask1 + " --sampler goal-bias --max-iterations 2000 --seed " +
                              rec["seed"].dump() + " --start " + start);
    ASSERT_EQ(replay.status, 0) << replay.err;
    auto again = nlohmann::json::parse(replay.out);
    for (const char* key : {"query", "trial", "time_s", "iterations_per_s"}) {
      rec.erase(key);
      again.erase(key);
    }
    EXPECT_EQ(rec, again);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace

namespace {

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(Cli, CollectIsDeterministicWhateverTheThreadCount) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("rrtbench_collect_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string task2 = std::string(RRTBENCH_SOURCE_DIR) + "/scenarios/task2.json";
  const CliRun a = run("collect --scenario " + task2 + " --jobs 1 --out " + (dir / "a.json").string());
  const CliRun b = run("collect --scenario " + task2 + " --jobs 2 --out " + (dir / "b.json").string());
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(read_file(dir / "a.json"), read_file(dir / "b.json"));
  const auto summary = nlohmann::json::parse(a.out);
  const auto dist = nlohmann::json::parse(read_file(dir / "a.json"));
  EXPECT_EQ(summary["m"], dist["m"]);
  EXPECT_EQ(dist["samples"].size(), dist["m"].get<std::size_t>());
  EXPECT_EQ(summary["runs"], 20);
  // m is the sum over successful runs of (path vertices - 1): the root has no sample.
  int expected_m = 0;
  for (const auto& r : dist["collection"]["run_list"])
    if (r["success"].get<bool>()) expected_m += r["path_vertices"].get<int>() - 1;
  EXPECT_EQ(dist["m"].get<int>(), expected_m);
  // The file plans: every learned sampler reads it back for the same scenario.
  for (const char* sampler : {"custom", "custom-joint", "gmm", "kde"}) {
    const CliRun p = run("plan --scenario " + task2 + " --sampler " + sampler + " --distribution " + (dir / "a.json").string() +
                         " --max-iterations 300");
    EXPECT_EQ(p.status, 0) << sampler << ": " << p.err;
    // gmm and kde count their draws, and those that fell outside the bounds, in the record.
    if (std::string(sampler) == "gmm" || std::string(sampler) == "kde") {
      const auto record = nlohmann::json::parse(p.out);
      ASSERT_TRUE(record.contains("sampler_counters")) << p.out;
      EXPECT_EQ(record["sampler_counters"]["draws"], record["iterations"]) << sampler;
      EXPECT_TRUE(record["sampler_counters"].contains("redrawn")) << sampler;
    }
  }
  // ... and refuses it for another scenario.
  const CliRun wrong = run("plan --scenario " + kTask1 + " --sampler custom --distribution " + (dir / "a.json").string());
  EXPECT_EQ(wrong.status, 2);
  EXPECT_NE(wrong.err.find("task2"), std::string::npos) << wrong.err;
  std::filesystem::remove_all(dir);
}

TEST(Cli, CollectWithNoSuccessfulRunSaysSoAndWritesNothing) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("rrtbench_empty_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string scenario = (dir / "hopeless.json").string();
  std::ofstream(scenario) << rrtbench::testing::fixture_that_never_succeeds(2);
  const std::string out = (dir / "dist.json").string();
  const CliRun r = run("collect --scenario " + scenario + " --out " + out);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("task1: S is empty: none of the 2 U-PDF construction runs (1 construction queries x 2 tests) succeeded"),
            std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}

TEST(Cli, CustomSamplersNeedADistributionAndOthersTakeNone) {
  const CliRun a = run("plan --scenario " + kTask1 + " --sampler custom");
  EXPECT_EQ(a.status, 2);
  EXPECT_NE(a.err.find("needs a distribution"), std::string::npos) << a.err;
  const CliRun b = run("plan --scenario " + kTask1 + " --sampler uniform --draw rejection");
  EXPECT_EQ(b.status, 2);
  EXPECT_NE(b.err.find("sampler uniform takes no --draw"), std::string::npos) << b.err;
  const CliRun d = run("plan --scenario " + kTask1 + " --sampler goal-bias --distribution " +
                       std::string(RRTBENCH_SOURCE_DIR) + "/results/distributions/task1.json");
  EXPECT_EQ(d.status, 2);
  EXPECT_NE(d.err.find("sampler goal-bias takes no --distribution"), std::string::npos) << d.err;
  const CliRun c = run("plan --scenario " + kTask1 + " --sampler custom --distribution /nonexistent/d.json");
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("/nonexistent/d.json"), std::string::npos) << c.err;
}

// Every command explains itself: `rrtbench CMD --help`, `rrtbench help CMD` and `rrtbench --help CMD`
// print the same help and exit 0, and every option the help lists is one the command accepts.
TEST(Cli, EveryCommandHasHelpAndTakesEveryOptionItLists) {
  const CliRun overview = run("--help");
  ASSERT_EQ(overview.status, 0) << overview.err;
  std::vector<std::string> names;
  std::istringstream lines(overview.out);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("  rrtbench ", 0) == 0) names.push_back(line.substr(11, line.find(' ', 11) - 11));
  ASSERT_GE(names.size(), 9u) << overview.out;
  for (const std::string& name : names) {
    const CliRun a = run(name + " --help"), b = run("help " + name), c = run("--help " + name);
    EXPECT_EQ(a.status, 0) << name << ": " << a.err;
    EXPECT_EQ(a.out, b.out) << name;
    EXPECT_EQ(a.out, c.out) << name;
    EXPECT_EQ(a.out.rfind("usage: rrtbench " + name, 0), 0u) << a.out;
    std::istringstream help(a.out);
    for (std::string line; std::getline(help, line);) {
      if (line.rfind("  --", 0) != 0) continue;
      const std::string flag = line.substr(2, line.find(' ', 2) - 2);
      // The flags are checked in order before anything runs: an unknown one after it stops the
      // command there, so nothing is planned or written.
      const CliRun r = run(name + " " + flag + " x --not-an-option 1");
      EXPECT_EQ(r.err.find("unknown option " + flag), std::string::npos) << name << " lists " << flag << " but refuses it";
      EXPECT_NE(r.err.find("unknown option --not-an-option"), std::string::npos) << name << " " << flag << ": " << r.err;
    }
  }
  const CliRun version = run("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out.rfind("rrtbench 0.", 0), 0u) << version.out;
  EXPECT_NE(version.out.find("(commit "), std::string::npos) << version.out;
  const CliRun unknown = run("help frobnicate");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("unknown command \"frobnicate\""), std::string::npos) << unknown.err;
}

// The README's command-line block is the program's own --help.
TEST(Cli, ReadmeShowsTheHelp) {
  const std::string readme = rrtbench::testing::read_source_file("README.md");
  const std::string marker = "<!-- rrtbench --help -->\n```text\n";
  const auto at = readme.find(marker);
  ASSERT_NE(at, std::string::npos) << "README.md has no " << marker;
  const auto begin = at + marker.size();
  const auto end = readme.find("```", begin);
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(readme.substr(begin, end - begin), run("--help").out)
      << "README.md's command-line block differs from rrtbench --help: paste the program's output there";
}

}  // namespace
