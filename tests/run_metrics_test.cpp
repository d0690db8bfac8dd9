// The run metrics: the registry's shape, closed-form values on hand-built trees, the summariser,
// and runs.csv's columns coming from the registry, read by name in every version rrtbench wrote.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include "core/planning/planner_registry.h"
#include "core/run_metrics/run_metric.h"
#include "core/run_metrics/summary.h"
#include "core/samplers/sampler_registry.h"
#include "core/scenario.h"
#include "runner/csv.h"
#include "runner/runs_csv.h"
#include "test_support.h"

namespace rrtbench {
namespace {

TEST(RunMetricRegistry, ColumnsAndTableNamesAreUniqueAndTimingComesLast) {
  const auto& metrics = run_metrics();
  std::set<std::string> columns, tables;
  bool timing_seen = false;
  for (const RunMetricSpec& m : metrics) {
    EXPECT_TRUE(columns.insert(m.column).second) << m.column;
    if (!m.table_name.empty()) {
      EXPECT_TRUE(tables.insert(m.table_name).second) << m.table_name;
    }
    EXPECT_FALSE(m.label.empty()) << m.column;
    EXPECT_TRUE(m.compute) << m.column;
    EXPECT_TRUE(!timing_seen || m.timing) << m.column << " after a timing metric";
    timing_seen = timing_seen || m.timing;
    if (m.summary == MetricSummary::kProportion) {
      EXPECT_EQ(m.kind, MetricKind::kBoolean) << m.column;
    }
  }
  // The paper's five columns are tabulated under the names results/paper/ uses.
  for (const char* name : {"tree_density", "connectivity", "path_vertices", "path_m", "success_rate"})
    EXPECT_NE(table_metric(name), nullptr) << name;
  EXPECT_EQ(table_metric("nope"), nullptr);
  EXPECT_THROW((void)run_metric_index("nope"), std::invalid_argument);
}

// A hand-built tree: 0 -> 1 -> 2 is the final path, 0 -> 3 the first one; 4 is pruned.
struct HandTree {
  StateSpace space = testing::task1_space();
  Metric metric = builtin_metrics().at("kinematic").build({{"position_weight", 0.8}, {"heading_weight", 0.2}}, space);
  Problem problem;
  Tree tree;
  PlanOutcome outcome;
  HandTree() {
    problem.space = &space;
    problem.metric = &metric;
    tree.add({0.0, 0.0, 0.0}, -1, -1, {});
    tree.add({0.3, 0.4, 0.0}, 0, 1, {});  // 0.5 m from the root
    tree.add({0.3, 0.6, 0.0}, 1, 2, {});  // 0.2 m on
    tree.add({0.0, 1.0, 0.0}, 0, 3, {});  // 1.0 m from the root
    tree.add({0.1, 0.1, 0.0}, 0, 4, {});
    tree.remove(4);
    outcome.success = true;
    outcome.iterations = 10;
    outcome.path = {0, 1, 2};
    outcome.goal_vertex = 2;
    outcome.first_path = {0, 3};
    outcome.first_solution_iteration = 4;
    outcome.collision_checks = 77;
    outcome.time_s = 0.5;
  }
  MetricValues values() const { return compute_run_metrics(problem, tree, outcome); }
};

TEST(RunMetrics, ClosedFormValuesOnAHandBuiltTree) {
  const HandTree h;
  const MetricValues v = h.values();
  ASSERT_EQ(v.size(), run_metrics().size());
  EXPECT_EQ(metric_value(v, "success"), 1.0);
  EXPECT_EQ(metric_value(v, "iterations"), 10);
  EXPECT_EQ(metric_value(v, "tree_vertices"), 4);   // the pruned vertex does not count
  EXPECT_EQ(metric_value(v, "added_vertices"), 4);  // but it was added
  EXPECT_DOUBLE_EQ(metric_value(v, "connectivity"), 0.4);
  EXPECT_EQ(metric_value(v, "path_vertices"), 3);
  EXPECT_NEAR(metric_value(v, "path_length_m"), 0.7, 1e-15);
  EXPECT_NEAR(metric_value(v, "first_path_m"), 1.0, 1e-15);
  EXPECT_EQ(metric_value(v, "first_solution_iteration"), 4);
  EXPECT_EQ(metric_value(v, "collision_checks"), 77);
  EXPECT_EQ(metric_value(v, "time_s"), 0.5);
  // The cost is the task metric summed over the path's edges: 0.8 * step / diagonal here.
  const double diagonal = std::hypot(1.8, 1.125);
  EXPECT_NEAR(metric_value(v, "best_cost"), 0.8 * 0.5 / diagonal + 0.8 * 0.2 / diagonal, 1e-15);
}

TEST(RunMetrics, AFailureHasNoPathFigures) {
  HandTree h;
  h.outcome.success = false;
  h.outcome.path.clear();
  h.outcome.first_path.clear();
  h.outcome.first_solution_iteration = -1;
  const MetricValues v = h.values();
  for (const char* c : {"success", "path_vertices", "path_length_m", "first_path_m", "first_solution_iteration", "best_cost"})
    EXPECT_EQ(metric_value(v, c), 0.0) << c;
}

TEST(RunsSummary, EachMetricIsSummarisedAsItsSpecSays) {
  HandTree h;
  const MetricValues ok = h.values();
  h.outcome.success = false;
  h.outcome.path.clear();
  h.outcome.iterations = 20;
  const MetricValues failed = h.values();
  const RunsSummary s = summarise_runs({&ok, &failed, &failed, &failed});
  EXPECT_EQ(s.runs, 4);
  EXPECT_EQ(s.successes, 1);
  const Interval rate = s.of("success");
  EXPECT_DOUBLE_EQ(rate.estimate, 0.25);
  EXPECT_DOUBLE_EQ(rate.lower, wilson_interval(1, 4).lower);
  EXPECT_DOUBLE_EQ(s.of("iterations").estimate, 17.5);              // over all runs
  EXPECT_NEAR(s.of("path_length_m").estimate, 0.7, 1e-15);         // over the one success
  EXPECT_EQ(s.of("path_length_m").lower, s.of("path_length_m").upper);  // one value: no width
  const RunsSummary none = summarise_runs({&failed});
  EXPECT_TRUE(std::isnan(none.of("path_length_m").estimate));
}

TEST(RunSummary, AMetricARunDidNotRecordHasNoSummary) {
  const HandTree h;
  const MetricValues ok = h.values();
  MetricValues old = ok;  // a row of an older runs.csv: no connectivity, no best cost
  old[static_cast<std::size_t>(run_metric_index("connectivity"))] = std::numeric_limits<double>::quiet_NaN();
  old[static_cast<std::size_t>(run_metric_index("best_cost"))] = std::numeric_limits<double>::quiet_NaN();
  const RunsSummary s = summarise_runs({&ok, &old});
  EXPECT_EQ(s.successes, 2);
  EXPECT_TRUE(std::isnan(s.of("connectivity").estimate));
  EXPECT_TRUE(std::isnan(s.of("connectivity").lower));
  EXPECT_TRUE(std::isnan(s.of("best_cost").estimate));
  EXPECT_DOUBLE_EQ(s.of("iterations").estimate, ok[static_cast<std::size_t>(run_metric_index("iterations"))]);
  EXPECT_DOUBLE_EQ(s.of("success").estimate, 1.0);
  // A proportion too: a boolean metric not recorded is not a 1 (NaN != 0).
  MetricValues no_success = ok;
  no_success[static_cast<std::size_t>(run_metric_index("success"))] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(summarise_runs({&ok, &no_success}).of("success").estimate));
}

TEST(RunsCsv, ColumnsAreTheIdentityTheStartAndEveryRegisteredMetric) {
  const std::vector<std::string> header = cli::split_csv_line(cli::runs_csv_header().substr(0, cli::runs_csv_header().size() - 1), "h");
  std::vector<std::string> expected = {"task", "variant", "planner", "sampler", "query", "trial", "seed"};
  for (const auto& c : cli::kStartColumns) expected.push_back("start_" + c);
  for (const RunMetricSpec& m : run_metrics()) expected.push_back(m.column);
  EXPECT_EQ(header, expected);
  // A row survives writing and reading exactly, and the line without time drops the timing columns.
  const HandTree h;
  const cli::RunResult row{cli::RunKey{"task1", "base", "rrt", "custom", 3, 2}, 1234567890123ULL, 3, State{0.25, 0.3, -0.1}, h.values(), {}};
  const cli::RunResult back = cli::parse_csv_line(cli::to_csv_line(row).substr(0, cli::to_csv_line(row).size() - 1), "x");
  EXPECT_EQ(back.key, row.key);
  EXPECT_EQ(back.seed, row.seed);
  EXPECT_EQ(back.dim, 3);
  EXPECT_EQ(back.start, row.start);
  EXPECT_EQ(back.metrics, row.metrics);
  const std::string without = cli::to_csv_line_without_time(row);
  EXPECT_EQ(cli::split_csv_line(without, "x").size(), expected.size() - 1);
  EXPECT_THROW((void)cli::parse_csv_line(without, "x"), std::runtime_error);
}

// runs.csv in a temporary file, removed with the test.
class RunsCsvFile : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() / ("rrtbench_runs_csv_" + std::to_string(::getpid()) + ".csv")).string();
  }
  void TearDown() override { std::filesystem::remove(path_); }
  const std::string& with(const std::string& text) {
    std::ofstream(path_, std::ios::binary) << text;
    return path_;
  }
  // read_runs_csv's message, or "" when it reads.
  std::string error(const std::string& text) {
    try {
      (void)cli::read_runs_csv(with(text));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
  std::string path_;
};

std::string today_header() { return cli::runs_csv_header().substr(0, cli::runs_csv_header().size() - 1); }

std::string text_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// `line`'s fields in `order` (indices into them).
std::string reordered(const std::string& line, const std::vector<std::size_t>& order) {
  const std::vector<std::string> f = cli::split_csv_line(line, "test");
  std::vector<std::string> out;
  for (std::size_t i : order) out.push_back(f.at(i));
  std::string text = cli::csv_line(out);
  text.pop_back();
  return text;
}

TEST(RunsCsv, TheVersionTableEndsWithTodaysHeaderAndItsColumnCountsTellVersionsApart) {
  const cli::RunsCsvSchema& today = cli::RunsCsvSchema::today();
  ASSERT_TRUE(today.version().has_value()) << "a column was added to runs.csv: add its version to runs_csv.cpp's table";
  EXPECT_EQ(*today.version(), cli::runs_csv_version());
  EXPECT_EQ(cli::runs_csv_version(), 3);
  EXPECT_TRUE(today.is_today());
  EXPECT_EQ(today.version_text(), "3");
  // A journal without a header is told by its column count (runner/journal.h).
  std::set<std::size_t> counts;
  for (int v = 1; v <= cli::runs_csv_version(); ++v) {
    std::optional<cli::RunsCsvSchema> found;
    for (std::size_t n = 1; n <= today.columns() && !found; ++n)
      if (auto s = cli::RunsCsvSchema::of_column_count(n); s && s->version() == v) found = s;
    ASSERT_TRUE(found.has_value()) << "version " << v;
    EXPECT_TRUE(counts.insert(found->columns()).second) << "two versions of " << found->columns() << " columns";
  }
  EXPECT_EQ(counts, (std::set<std::size_t>{11, 20, 25}));
  EXPECT_FALSE(cli::RunsCsvSchema::of_column_count(5).has_value());
}

// Every runs.csv the repository holds (its results and the documents' data) reads, as the
// version it was written in.
TEST(RunsCsv, EveryCommittedRunsCsvReadsAsItsVersion) {
  const std::map<std::string, int> expected = {{"results/ompl/runs.csv", 1},
                                               {"results/ompl/any_vertex/runs.csv", 1},
                                               {"results/ompl/sst/runs.csv", 3},
                                               {"results/transfer/runs.csv", 3}};
  std::set<std::string> seen;
  namespace fs = std::filesystem;
  const fs::path root = testing::source_path("");  // ends in "/": fs::relative below is to the tree
  for (const char* top : {"results", "docs", "tests/data"})
    for (const auto& e : fs::recursive_directory_iterator(root / top)) {
      const std::string name = e.path().filename().string();
      if (name != "runs.csv" && name != "runs.journal.csv") continue;
      const std::string relative = fs::relative(e.path(), root).string();
      SCOPED_TRACE(relative);
      seen.insert(relative);
      const cli::RunsCsvSchema schema = cli::read_runs_csv_schema(e.path().string());
      ASSERT_TRUE(schema.version().has_value()) << "not a version rrtbench wrote";
      if (expected.count(relative)) {
        EXPECT_EQ(*schema.version(), expected.at(relative));
      }
      const std::string text = text_of(e.path().string());
      const std::vector<cli::RunResult> rows = cli::read_runs_csv(e.path().string());
      EXPECT_EQ(static_cast<long>(rows.size()), std::count(text.begin(), text.end(), '\n') - 1);
    }
  for (const auto& [file, version] : expected) EXPECT_TRUE(seen.count(file)) << file << " is gone: update this test";
}

TEST(RunsCsv, AVersion1FilesRowsHaveTheirImpliedIdentityAndTheMetricsItHadNotAreNaN) {
  const std::string file = testing::source_path("results/ompl/runs.csv");
  const std::vector<cli::RunResult> rows = cli::read_runs_csv(file);
  ASSERT_EQ(rows.size(), 3000u);
  // task1,0,5448002452215759466,rrtbench,0,10000,8142,149949,0,0.027943267476375083,0.034285156999999997
  const cli::RunResult& r = rows.front();
  EXPECT_EQ(r.key, (cli::RunKey{"task1", "base", "rrtbench", "uniform", -1, 0}));
  EXPECT_EQ(r.seed, 5448002452215759466ULL);
  EXPECT_EQ(r.dim, 0);
  EXPECT_FALSE(r.success());
  EXPECT_EQ(r.metric("iterations"), 10000);
  EXPECT_EQ(r.metric("tree_vertices"), 8142);
  EXPECT_EQ(r.metric("collision_checks"), 149949);
  EXPECT_EQ(r.metric("path_vertices"), 0);
  EXPECT_EQ(r.metric("time_s"), 0.034285156999999997);
  for (const char* absent : {"added_vertices", "connectivity", "path_length_m", "first_solution_iteration", "first_path_m", "best_cost"})
    EXPECT_TRUE(std::isnan(r.metric(absent))) << absent;
  // Written again in today's columns, an absent metric is an empty cell, read back as NaN.
  const std::string line = cli::to_csv_line(r);
  EXPECT_NE(line.find(",10000,8142,,,0,,149949,,,,"), std::string::npos) << line;
  const cli::RunResult back = cli::parse_csv_line(line.substr(0, line.size() - 1), "x");
  EXPECT_EQ(cli::to_csv_line(back), line);
}

TEST_F(RunsCsvFile, AVersion2FileIsOfTheBaseScenarioAndTheRrtPlanner) {
  const std::string header = "task,sampler,query,trial,seed,start_x_m,start_y_m,start_theta_rad,start_vx_mps,"
                             "start_vy_mps,start_r_radps,success,iterations,tree_vertices,added_vertices,connectivity,"
                             "path_vertices,path_length_m,collision_checks,time_s\n";
  const std::string file = with(header + "task2,custom,3,1,77,0.5,0.25,0,,,,1,40,30,29,0.725,6,1.5,900,0.01\n");
  EXPECT_EQ(cli::read_runs_csv_schema(file).version(), 2);
  const std::vector<cli::RunResult> rows = cli::read_runs_csv(file);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].key, (cli::RunKey{"task2", "base", "rrt", "custom", 3, 1}));
  EXPECT_EQ(rows[0].dim, 3);
  EXPECT_EQ(rows[0].metric("connectivity"), 0.725);
  EXPECT_EQ(rows[0].metric("path_length_m"), 1.5);
  EXPECT_TRUE(std::isnan(rows[0].metric("first_solution_iteration")));
  EXPECT_TRUE(std::isnan(rows[0].metric("best_cost")));
}

TEST_F(RunsCsvFile, AHeaderWithAnUnknownAMissingOrARepeatedColumnIsRefusedNamingIt) {
  const std::string header = today_header();
  const std::string row = cli::to_csv_line(cli::parse_csv_line(
      "task1,base,rrt,uniform,0,0,1,0.25,0.5,0,,,,1,10,5,4,0.4,3,1.25,99,7,1.5,1.25,0.001", "row"));
  EXPECT_EQ(error(header + "\n" + row), "");
  EXPECT_EQ(error(header + ",tree_depth\n" + row.substr(0, row.size() - 1) + ",4\n"),
            path_ + ": line 1: unknown column \"tree_depth\" (written by a newer rrtbench?)");
  // Today's header without variant: no version has those columns, so nothing implies a variant.
  const std::size_t variant = header.find(",variant");
  const std::string no_variant = header.substr(0, variant) + header.substr(variant + 8);
  EXPECT_EQ(error(no_variant + "\n"), path_ + ": line 1: no column \"variant\" (a runs.csv has task, variant, planner, "
                                              "sampler, query, trial, seed and success)");
  const std::size_t success = header.find(",success");
  EXPECT_NE(error(header.substr(0, success) + header.substr(success + 8) + "\n").find(": line 1: no column \"success\""),
            std::string::npos);
  EXPECT_EQ(error(header + ",seed\n"), path_ + ": line 1: column \"seed\" appears twice");
  EXPECT_EQ(error(""), path_ + ": line 1: no header (the file is empty)");
  // A version's own columns do not carry over to another: scenario is version 1's name for task.
  const std::size_t task = header.find("task,");
  EXPECT_EQ(error("scenario" + header.substr(task + 4) + "\n"),
            path_ + ": line 1: unknown column \"scenario\" (written by a newer rrtbench?)");
}

TEST_F(RunsCsvFile, ColumnsInAnotherOrderReadTheSameRowsAndASubsetIsAnUnknownVersion) {
  const std::string source = text_of(testing::source_path("results/transfer/runs.csv"));
  std::vector<std::string> lines;
  for (std::size_t begin = 0, end; lines.size() < 40 && (end = source.find('\n', begin)) != std::string::npos; begin = end + 1)
    lines.push_back(source.substr(begin, end - begin));
  std::vector<std::size_t> order(cli::RunsCsvSchema::today().columns());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = order.size() - 1 - i;
  std::string text, original;
  for (const std::string& l : lines) {
    text += reordered(l, order) + "\n";
    original += l + "\n";
  }
  const cli::RunsCsvSchema schema = cli::read_runs_csv_schema(with(text));
  EXPECT_EQ(schema.version(), 3);
  EXPECT_FALSE(schema.is_today());
  const std::vector<cli::RunResult> shuffled = cli::read_runs_csv(path_);
  const std::vector<cli::RunResult> rows = cli::read_runs_csv(with(original));
  ASSERT_EQ(shuffled.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(cli::to_csv_line(shuffled[i]), cli::to_csv_line(rows[i])) << i;
  // Without best_cost and the start columns (in the original order): no version has these,
  // and best_cost is NaN.
  std::vector<std::size_t> subset;
  for (std::size_t i = 0; i < order.size(); ++i)
    if (i != 23 && (i < 7 || i > 12)) subset.push_back(i);
  text.clear();
  for (const std::string& l : lines) text += reordered(l, subset) + "\n";
  EXPECT_EQ(cli::read_runs_csv_schema(with(text)).version_text(), "unknown");
  const std::vector<cli::RunResult> fewer = cli::read_runs_csv(path_);
  ASSERT_EQ(fewer.size(), rows.size());
  EXPECT_EQ(fewer[0].key, rows[0].key);
  EXPECT_EQ(fewer[0].dim, 0);
  EXPECT_TRUE(std::isnan(fewer[0].metric("best_cost")));
  EXPECT_EQ(fewer[0].metric("tree_vertices"), rows[0].metric("tree_vertices"));
}

TEST(RunsCsv, TheLongestPossibleRowFitsTheRowBound) {
  // Longest names the identity can hold (a plan's configured planners and samplers are safe
  // names too) and numbers of the most characters %.17g writes.
  const std::string planner(kMaxNameLength, 'p'), sampler(kMaxNameLength, 's');
  const double widest = -1.2345678901234567e-300;
  State start;
  start.fill(widest);
  MetricValues metrics(run_metrics().size(), widest);
  const cli::RunResult row{cli::RunKey{std::string(kMaxNameLength, 't'), std::string(kMaxNameLength, 'v'), planner, sampler,
                                    std::numeric_limits<int>::max(), std::numeric_limits<int>::max()},
                        std::numeric_limits<std::uint64_t>::max(), kMaxStateDim, start, metrics, {}};
  const std::string line = cli::to_csv_line(row);
  EXPECT_LE(line.size(), cli::kMaxRunRowBytes) << line;
}

}  // namespace
}  // namespace rrtbench
