// `rrtbench reproduce` as CI and a cluster use it: thread-count independence, resume after an
// interruption, replay of single rows, shards merged by `rrtbench table`, bad plans.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "core/run_metrics/run_metric.h"
#include "core/samplers/sampler_registry.h"
#include "runner/csv.h"
#include "runner/runs_csv.h"
#include "shell_run.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

const std::string kExe = RRTBENCH_EXE;
const std::string kSource = RRTBENCH_SOURCE_DIR;

using Result = rrtbench::testing::ShellRun;
using namespace rrtbench;
using namespace rrtbench::cli;

Result sh(const std::string& cmd) { return rrtbench::testing::run_shell(cmd); }

std::string read(const fs::path& p) { return rrtbench::testing::file_text(p.string()); }

std::string runs_without_time(const fs::path& dir) { return rrtbench::testing::runs_without_time(dir.string()); }

class Reproduce : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("rrtbench_reproduce_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  // Task 2 with every sampler it has in the paper's plan, one trial per query: 30 runs.
  std::string run(const std::string& dir, const std::string& extra = "") {
    return kExe + " reproduce --plan " + kSource + "/scenarios/experiments/paper.json --paper " + kSource +
           "/results/paper --tasks 2 --trials 1 --out " + (root_ / dir).string() + " " + extra;
  }
  void expect_same_outputs(const std::string& a, const std::string& b) {
    EXPECT_EQ(runs_without_time(root_ / a), runs_without_time(root_ / b));
    for (const char* f : {"table.csv", "comparison.csv", "claims.csv", "collection.csv", "distributions/task2.json"})
      EXPECT_EQ(read(root_ / a / f), read(root_ / b / f)) << f;
  }
  fs::path root_;
};

TEST_F(Reproduce, OutputsDoNotDependOnTheNumberOfThreads) {
  ASSERT_EQ(sh(run("one", "--jobs 1")).status, 0);
  ASSERT_EQ(sh(run("two", "--jobs 2")).status, 0);
  expect_same_outputs("one", "two");
  for (const char* f : {"runs.csv", "table.csv", "comparison.csv", "claims.csv", "collection.csv", "manifest.json"})
    EXPECT_TRUE(fs::exists(root_ / "one" / f)) << f;
  EXPECT_FALSE(fs::exists(root_ / "one" / "runs.journal.csv"));
  // The manifest says which runs.csv columns these are, after the fields it had before.
  const std::string manifest = read(root_ / "one" / "manifest.json");
  EXPECT_NE(manifest.find("  \"planner_time_s\": "), std::string::npos) << manifest;
  EXPECT_EQ(manifest.substr(manifest.find("\n  \"runs_csv_version\"")),
            "\n  \"runs_csv_version\": " + std::to_string(rrtbench::cli::runs_csv_version()) + "\n}\n");
  // 3 samplers x 10 queries x 1 trial, plus the header.
  const std::string runs = runs_without_time(root_ / "one");
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 31);
}

TEST_F(Reproduce, AnInterruptedRunResumesToTheSameOutputs) {
  ASSERT_EQ(sh(run("whole")).status, 0);
  // Run again when finished: nothing is redone, runs.csv keeps even its time column.
  const std::string before = read(root_ / "whole" / "runs.csv");
  const Result again = sh(run("whole"));
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("0 runs in"), std::string::npos) << again.err;
  EXPECT_EQ(read(root_ / "whole" / "runs.csv"), before);
  // Stopped on purpose after 7 runs (exit 3), then resumed.
  const Result part = sh(run("resumed", "--max-runs 7"));
  EXPECT_EQ(part.status, 3) << part.err;
  EXPECT_NE(part.err.find("run the same command again to resume"), std::string::npos);
  EXPECT_FALSE(fs::exists(root_ / "resumed" / "runs.csv"));  // no output before the end
  ASSERT_EQ(sh(run("resumed")).status, 0);
  expect_same_outputs("whole", "resumed");
  // Killed without warning partway (SIGKILL: no chance to clean up), then resumed.
  // (The whole run takes about 1.3 s on one thread here; 0.4 s stops it in the collection or
  // in the runs, and either must resume.)
  sh("timeout -s KILL 0.4 " + run("killed", "--jobs 1"));
  EXPECT_FALSE(fs::exists(root_ / "killed" / "runs.csv")) << "the kill came after the end";
  ASSERT_EQ(sh(run("killed")).status, 0);
  expect_same_outputs("whole", "killed");
}

TEST_F(Reproduce, EveryRowReplaysWithPlan) {
  ASSERT_EQ(sh(run("r")).status, 0);
  std::ifstream in(root_ / "r" / "runs.csv");
  std::string line;
  std::getline(in, line);
  int checked = 0;
  for (int n = 0; std::getline(in, line); ++n) {
    if (n % 7 != 0) continue;  // a sample of the rows, every sampler among them
    const RunResult row = parse_csv_line(line, "runs.csv");
    std::string cmd = kExe + " plan --scenario " + kSource + "/scenarios/task2.json --planner " + row.key.planner +
                      " --sampler " + row.key.sampler + " --seed " + std::to_string(row.seed) + " --start " +
                      exact_number(row.start[0]) + "," + exact_number(row.start[1]) + "," + exact_number(row.start[2]);
    if (sampler_spec(row.key.sampler).needs_distribution)
      cmd += " --distribution " + (root_ / "r" / "distributions" / "task2.json").string();
    const Result p = sh(cmd);
    ASSERT_EQ(p.status, 0) << p.err;
    const auto j = nlohmann::json::parse(p.out);
    // Every metric of the row but time, by the registry's column names.
    for (const RunMetricSpec& m : run_metrics()) {
      if (m.timing) continue;
      const nlohmann::json& v = j.at(m.column);
      EXPECT_EQ(v.is_boolean() ? double(v.get<bool>()) : v.get<double>(), row.metric(m.column)) << m.column << ": " << line;
    }
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

// The paper's plan with planners rrt and sst, in the test's directory.
fs::path two_planner_plan(const fs::path& root) {
  std::string text = read(kSource + "/scenarios/experiments/paper.json");
  const std::string anchor = R"("trials": 10,)";
  text.replace(text.find(anchor), anchor.size(), anchor + R"( "planners": ["rrt", "sst"],)");
  for (std::size_t at; (at = text.find("\"../task")) != std::string::npos;) text.replace(at, 4, "\"" + kSource + "/scenarios/");
  const fs::path p = root / "two_planners.json";
  std::ofstream(p) << text;
  return p;
}

// The rows of dir/runs.csv whose key `keep` accepts, without their timing columns.
template <class Keep>
std::string rows_where(const fs::path& dir, Keep keep) {
  std::string out;
  for (const RunResult& r : read_runs_csv((dir / "runs.csv").string()))
    if (keep(r.key)) out += to_csv_line_without_time(r) + "\n";
  return out;
}

std::string rows_of(const fs::path& dir, const std::string& planner) {
  return rows_where(dir, [&](const RunKey& k) { return k.planner == planner; });
}

TEST_F(Reproduce, ASecondPlannerChangesNoRunOfTheFirstAndNothingDependsOnThreads) {
  const fs::path plan = two_planner_plan(root_);
  auto two = [&](const std::string& dir, const std::string& jobs) {
    return kExe + " reproduce --plan " + plan.string() + " --paper " + kSource +
           "/results/paper --tasks 2 --trials 1 --jobs " + jobs + " --out " + (root_ / dir).string();
  };
  ASSERT_EQ(sh(run("rrt_only")).status, 0);
  const Result a = sh(two("both1", "1"));
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(sh(two("both2", "2")).status, 0);
  const std::string rrt = rows_of(root_ / "rrt_only", "rrt");
  EXPECT_EQ(rows_of(root_ / "both1", "rrt"), rrt);
  EXPECT_EQ(std::count(rrt.begin(), rrt.end(), '\n'), 30);
  const std::string sst = rows_of(root_ / "both1", "sst");
  EXPECT_EQ(std::count(sst.begin(), sst.end(), '\n'), 30);
  EXPECT_EQ(rows_of(root_ / "both2", "sst"), sst);
  EXPECT_EQ(runs_without_time(root_ / "both1"), runs_without_time(root_ / "both2"));
  for (const char* f : {"table.csv", "claims.csv", "transfer_claims.csv"})
    EXPECT_EQ(read(root_ / "both1" / f), read(root_ / "both2" / f)) << f;
  // Both planners' cells in the table; the transfer claims judged for sst on task 2 only.
  const std::string table = read(root_ / "both1" / "table.csv");
  EXPECT_NE(table.find("task2,base,sst,custom,10,"), std::string::npos) << table;
  EXPECT_NE(table.find("task2,base,rrt,custom,10,"), std::string::npos) << table;
  const std::string transfer = read(root_ / "both1" / "transfer_claims.csv");
  EXPECT_NE(transfer.find("X-sst-success-C-gt-U-t2,task2,sst,"), std::string::npos) << transfer;
  EXPECT_NE(transfer.find("not run"), std::string::npos);  // the tasks not planned
  EXPECT_FALSE(fs::exists(root_ / "rrt_only" / "transfer_claims.csv"));
}

TEST_F(Reproduce, APlannerWhoseParametersAScenarioLacksFailsBeforeAnyRun) {
  const fs::path plan = root_ / "sst_plan.json";
  std::ofstream(plan) << R"({"name": "x", "base_seed": 1, "trials": 1, "planners": ["rrt", "sst"], "tasks": [)"
                      << R"({"task": 1, "scenario": ")" << kSource << R"(/tests/data/good/fixture.json", "queries": 1, "samplers": ["uniform"]}]})";
  const Result r = sh(kExe + " reproduce --plan " + plan.string() + " --out " + (root_ / "sst").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/tasks/0/scenario: planner sst needs its parameters at /planner/sst"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root_ / "sst" / "runs.journal.csv"));
}

// The collection runs on the same workers as the runs that need no distribution: when it finds
// no successful run, reproduce stops with the collection's own message (not a hang, and not
// the secondary error of a run that was waiting for the distribution), on one thread or two.
TEST_F(Reproduce, ACollectionWithNoSuccessStopsWithItsOwnMessage) {
  const fs::path scenario = root_ / "hopeless.json";
  std::ofstream(scenario) << rrtbench::testing::fixture_that_never_succeeds(3);
  const fs::path plan = root_ / "hopeless_plan.json";
  std::ofstream(plan) << R"({"name": "x", "base_seed": 1, "trials": 2, "draw": "alias", "tasks": [{"task": 1, "scenario": ")"
                      << scenario.string() << R"(", "queries": 2, "samplers": ["custom", "uniform"]}]})";
  for (const char* jobs : {"1", "2"}) {
    const fs::path out = root_ / (std::string("hopeless") + jobs);
    const Result r = sh(kExe + " reproduce --plan " + plan.string() + " --paper " + kSource + "/results/paper --jobs " +
                        jobs + " --out " + out.string());
    EXPECT_NE(r.status, 0) << jobs;
    EXPECT_NE(r.err.find("task1: S is empty: none of the 3 U-PDF construction runs (1 construction queries x 3 tests) succeeded"),
              std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out / "distributions" / "task1.json")) << jobs;
    EXPECT_FALSE(fs::exists(out / "runs.csv")) << jobs;
  }
}

TEST_F(Reproduce, ShardsMergeIntoTheTablesOfOneRun) {
  ASSERT_EQ(sh(run("all")).status, 0);
  ASSERT_EQ(sh(run("s1", "--shard 1/3")).status, 0);
  ASSERT_EQ(sh(run("s2", "--shard 2/3")).status, 0);
  ASSERT_EQ(sh(run("s3", "--shard 3/3")).status, 0);
  const Result merge = sh(kExe + " table " + (root_ / "s1").string() + " " + (root_ / "s2").string() + " " +
                          (root_ / "s3").string() + " --paper " + kSource + "/results/paper --out " + (root_ / "merged").string());
  ASSERT_EQ(merge.status, 0) << merge.err;
  expect_same_outputs("all", "merged");
}

TEST_F(Reproduce, ATimeLimitIsPartOfTheConfigurationAndTheOutputsSayIt) {
  ASSERT_EQ(sh(run("plain")).status, 0);
  const Result limited = sh(run("limited", "--time-limit 1000"));
  ASSERT_EQ(limited.status, 0) << limited.err;
  EXPECT_NE(limited.err.find("warning: runs are time-limited (task2: 1000 s)"), std::string::npos) << limited.err;
  EXPECT_EQ(sh(run("plain")).err.find("time-limited"), std::string::npos);
  const auto config = nlohmann::json::parse(read(root_ / "limited" / "run_config.json"));
  EXPECT_EQ(config.at("tasks").at(0).at("time_limit_s").get<double>(), 1000.0);
  EXPECT_FALSE(nlohmann::json::parse(read(root_ / "plain" / "run_config.json")).at("tasks").at(0).contains("time_limit_s"));
  const std::string log = read(root_ / "limited" / "ompl" / "task2.log");
  EXPECT_NE(log.find("\n1000 seconds per run\n"), std::string::npos);
  EXPECT_NE(log.find("or either when the time limit is spent"), std::string::npos);
  EXPECT_NE(read(root_ / "plain" / "ompl" / "task2.log").find("\ninf seconds per run\n"), std::string::npos);
  // A limit no run reaches changes no run.
  expect_same_outputs("plain", "limited");
  // One every run reaches at once cuts every run, but not the collection: Algorithm 1's S and
  // distribution stay the same on every machine (and in every shard, which collects it again).
  const Result cut = sh(run("cut", "--time-limit 1e-9"));
  ASSERT_EQ(cut.status, 0) << cut.err;
  EXPECT_EQ(read(root_ / "cut" / "distributions" / "task2.json"), read(root_ / "plain" / "distributions" / "task2.json"));
  EXPECT_EQ(read(root_ / "cut" / "collection.csv"), read(root_ / "plain" / "collection.csv"));
  const auto cut_runs = read_runs_csv((root_ / "cut" / "runs.csv").string());
  ASSERT_FALSE(cut_runs.empty());
  for (const RunResult& r : cut_runs) {
    EXPECT_FALSE(r.success()) << r.key.text();
    EXPECT_EQ(r.metric("iterations"), 0.0) << r.key.text();
  }
  const Result bad = sh(run("bad", "--time-limit -1"));
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--time-limit: \"-1\" is not a positive number of seconds"), std::string::npos) << bad.err;
}

TEST_F(Reproduce, BadPlansFailBeforeAnyRun) {
  auto plan_with = [&](const std::string& from, const std::string& to) {
    std::string text = read(kSource + "/scenarios/experiments/paper.json");
    text.replace(text.find(from), from.size(), to);
    for (std::size_t at; (at = text.find("\"../task")) != std::string::npos;)
      text.replace(at, 4, "\"" + kSource + "/scenarios/");  // the plan now lives elsewhere
    const fs::path p = root_ / "bad_plan.json";
    std::ofstream(p) << text;
    return p;
  };
  struct Case {
    std::string from, to, message;
  };
  {  // task 3's scenario under task 2's name
    std::string t3 = read(kSource + "/scenarios/task3.json");
    t3.replace(t3.find("\"task3\""), 7, "\"task2\"");
    std::ofstream(root_ / "named_task2.json") << t3;
  }
  for (const Case& c : {Case{R"("uniform", "goal-bias", "custom"]},)", R"("uniform", "gaussian", "custom"]},)", "unknown sampler \"gaussian\""},
                        Case{R"("../task3.json")", R"("../task9.json")", "cannot open file"},
                        Case{R"("trials": 10)", R"("trials": 0)", "/trials: must be in [1, 1000000]"},
                        Case{R"("trials": 10)", R"("trials": 10, "planners": ["rrt", "prm"])", "/planners/1: unknown planner \"prm\""},
                        Case{R"("trials": 10)", R"("trials": 10, "planners": ["rrt", "rrt"])", "/planners/1: planner rrt appears twice"},
                        Case{R"("trials": 10)", R"("trials": 10, "planners": [])", "/planners: expected a non-empty array"},
                        // Duplicate run keys: runs counted twice, results depending on interruptions.
                        Case{R"("samplers": ["uniform", "goal-bias", "custom"]})", R"("samplers": ["uniform", "goal-bias", "uniform"]})",
                             "/tasks/0/samplers/2: sampler uniform appears twice"},
                        Case{R"("../task3.json")", R"("../task2.json")", "/tasks/2/scenario: " + kSource + "/scenarios/task2.json is already task 2"},
                        Case{R"("../task3.json")", "\"" + (root_ / "named_task2.json").string() + "\"",
                             "scenario name \"task2\" is also the name of " + kSource + "/scenarios/task2.json (task 2)"},
                        // 1.8 * 10^8 runs: std::bad_alloc (after the collection) before.
                        Case{R"("trials": 10)", R"("trials": 1000000)", "runs, more than one reproduce holds"}}) {
    const fs::path plan = plan_with(c.from, c.to);
    const Result r = sh(kExe + " reproduce --plan " + plan.string() + " --out " + (root_ / "bad").string());
    EXPECT_EQ(r.status, 2) << c.to;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    if (c.message == "runs, more than one reproduce holds") {  // a plan too big is no usage error
      EXPECT_EQ(r.err.find("usage:"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(root_ / "bad" / "runs.journal.csv"));
    EXPECT_FALSE(fs::exists(root_ / "bad" / "runs.csv"));
  }
  const Result t = sh(run("t", "--trials 0"));
  EXPECT_EQ(t.status, 2);
  // Bad options are found before anything is written: --tasks 1,1 moved task 1 twice (map::at,
  // a corrupt run_config.json), a bad --paper was read only after every run.
  for (const auto& [extra, message] : {std::pair{std::string("--tasks 2,2"), std::string("--tasks: task 2 is listed twice")},
                                       std::pair{"--paper " + (root_ / "no_paper").string(), std::string("--paper: ")}}) {
    const Result r = sh(kExe + " reproduce --plan " + kSource + "/scenarios/experiments/paper.json --trials 1 --out " +
                        (root_ / "early").string() + " " + (extra.rfind("--tasks", 0) == 0 ? "" : "--tasks 2 ") + extra);
    EXPECT_EQ(r.status, 2) << extra;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(root_ / "early" / "run_config.json")) << extra;
    EXPECT_FALSE(fs::exists(root_ / "early" / "runs.journal.csv")) << extra;
  }
  const Result s = sh(run("s", "--shard 3/2"));
  EXPECT_EQ(s.status, 2);
}

// Task 2 of the paper's plan (uniform and custom, 3 queries, 1 trial) with two variants: one that
// changes Δt, one that overrides a field with the value it has (the same scenario, as a
// replicate: its seeds and its collection are its own).
fs::path variant_plan(const fs::path& root, bool with_variants) {
  const fs::path p = root / (with_variants ? "variant_plan.json" : "no_variant_plan.json");
  std::ofstream(p) << R"({"name": "v", "base_seed": 1, "trials": 1, "draw": "alias", "tasks": [{"task": 2, "scenario": ")"
                   << kSource << R"(/scenarios/task2.json", "queries": 3, "samplers": ["uniform", "custom"])"
                   << (with_variants ? R"(, "variants": [{"name": "dt-0.3", "overrides": {"/planner/step_s": 0.3}},
                                           {"sweep": {"/planner/goal_bias": [0.05]}, "labels": {"/planner/goal_bias": "p"}}])"
                                     : "")
                   << "}]}";
  return p;
}


TEST_F(Reproduce, VariantsAreRunsOfTheirOwnWhateverTheThreadsShardsOrInterruptions) {
  const fs::path plan = variant_plan(root_, true);
  auto cmd = [&](const fs::path& p, const std::string& dir, const std::string& extra) {
    return kExe + " reproduce --plan " + p.string() + " --paper " + kSource + "/results/paper --out " +
           (root_ / dir).string() + " " + extra;
  };
  ASSERT_EQ(sh(cmd(variant_plan(root_, false), "plain", "--jobs 2")).status, 0);
  const Result one = sh(cmd(plan, "one", "--jobs 1"));
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_NE(one.err.find("collecting task2 variant dt-0.3 (Algorithm 1)"), std::string::npos) << one.err;
  ASSERT_EQ(sh(cmd(plan, "two", "--jobs 2")).status, 0);
  ASSERT_EQ(sh(cmd(plan, "s1", "--shard 1/2")).status, 0);
  ASSERT_EQ(sh(cmd(plan, "s2", "--shard 2/2")).status, 0);
  ASSERT_EQ(sh(kExe + " table " + (root_ / "s1").string() + " " + (root_ / "s2").string() + " --paper " + kSource +
               "/results/paper --out " + (root_ / "merged").string()).status, 0);
  EXPECT_EQ(sh(cmd(plan, "resumed", "--max-runs 5")).status, 3);
  ASSERT_EQ(sh(cmd(plan, "resumed", "")).status, 0);
  const std::vector<std::string> files = {"table.csv", "claims.csv", "collection.csv", "distributions/task2.json",
                                          "distributions/dt-0.3/task2.json", "distributions/p-0.05/task2.json",
                                          "variants/dt-0.3/task2.json", "variants/p-0.05/task2.json"};
  for (const char* other : {"two", "merged", "resumed"}) {
    EXPECT_EQ(runs_without_time(root_ / "one"), runs_without_time(root_ / other)) << other;
    for (const std::string& f : files) {
      EXPECT_TRUE(fs::exists(root_ / other / f)) << other << "/" << f;
      EXPECT_EQ(read(root_ / "one" / f), read(root_ / other / f)) << other << "/" << f;
    }
  }
  // 3 variants x 2 samplers x 3 queries; the base variant's runs, distribution and Table 1 are
  // those of the plan without variants.
  const std::string runs = runs_without_time(root_ / "one");
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 1 + 18);
  auto base_rows = [](const RunKey& k) { return k.variant == "base"; };
  EXPECT_EQ(rows_where(root_ / "one", base_rows), rows_where(root_ / "plain", base_rows));
  for (const char* f : {"distributions/task2.json", "collection.csv"})
    EXPECT_EQ(read(root_ / "one" / f), read(root_ / "plain" / f)) << f;
  // The replicate is the base scenario but not the base's runs: its collection's seeds, and so
  // its S, are its own (every one of its collection seeds differs from every one of the base's).
  const auto replicate = nlohmann::json::parse(read(root_ / "one" / "distributions/p-0.05/task2.json"));
  const auto base = nlohmann::json::parse(read(root_ / "one" / "distributions/task2.json"));
  std::set<std::uint64_t> base_seeds;
  for (const auto& r : base.at("collection").at("run_list")) base_seeds.insert(r.at("seed").get<std::uint64_t>());
  ASSERT_EQ(base_seeds.size(), 20u);
  for (const auto& r : replicate.at("collection").at("run_list"))
    EXPECT_EQ(base_seeds.count(r.at("seed").get<std::uint64_t>()), 0u) << r.dump();
  EXPECT_NE(replicate.at("samples"), base.at("samples"));
  EXPECT_EQ(replicate.at("scenario"), base.at("scenario"));
  const std::string table = read(root_ / "one" / "table.csv");
  for (const char* cell : {"task2,base,rrt,uniform,3,", "task2,dt-0.3,rrt,custom,3,", "task2,p-0.05,rrt,uniform,3,"})
    EXPECT_NE(table.find(cell), std::string::npos) << cell << "\n" << table;
  // Every variant's row replays alone from the files the run directory holds.
  for (const RunResult& row : read_runs_csv((root_ / "one" / "runs.csv").string())) {
    if (row.key.variant == "base" || row.key.query != 1) continue;
    const fs::path variant = row.key.variant;
    std::string c = kExe + " plan --scenario " + (root_ / "one" / "variants" / variant / "task2.json").string() +
                    " --sampler " + row.key.sampler + " --seed " + std::to_string(row.seed) + " --start " +
                    exact_number(row.start[0]) + "," + exact_number(row.start[1]) + "," + exact_number(row.start[2]);
    if (sampler_spec(row.key.sampler).needs_distribution)
      c += " --draw alias --distribution " + (root_ / "one" / "distributions" / variant / "task2.json").string();
    const Result p = sh(c);
    ASSERT_EQ(p.status, 0) << p.err;
    const auto j = nlohmann::json::parse(p.out);
    for (const char* m : {"success", "tree_vertices", "iterations"}) {
      const nlohmann::json& v = j.at(m);
      EXPECT_EQ(v.is_boolean() ? double(v.get<bool>()) : v.get<double>(), row.metric(m)) << m << ": " << row.key.text();
    }
  }
  // Another configuration in the same directory leaves none of the variants' files behind.
  const Result replaced = sh(cmd(variant_plan(root_, false), "one", ""));
  ASSERT_EQ(replaced.status, 0) << replaced.err;
  EXPECT_NE(replaced.err.find("removed the results of another configuration"), std::string::npos) << replaced.err;
  EXPECT_FALSE(fs::exists(root_ / "one" / "variants"));
  EXPECT_FALSE(fs::exists(root_ / "one" / "distributions" / "dt-0.3"));
  EXPECT_EQ(runs_without_time(root_ / "one"), runs_without_time(root_ / "plain"));
  // A changed variant is another configuration: no resume across it.
  std::string text = read(plan);
  text.replace(text.find("0.3}"), 3, "0.35");
  std::ofstream(plan) << text;
  ASSERT_EQ(sh(cmd(plan, "changed", "--max-runs 2")).status, 3);
  std::ofstream(plan) << read(variant_plan(root_, true));  // (rewritten as it was)
  const Result refused = sh(cmd(plan, "changed", ""));
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find("tasks/0/variants/0/overrides/~1planner~1step_s (0.35 vs 0.3)"), std::string::npos) << refused.err;
}

}  // namespace
