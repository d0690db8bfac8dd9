// The run metrics: the registry's shape, closed-form values on hand-built trees, the summariser,
// and runs.csv's columns coming from the registry.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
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

TEST(RunsCsv, TheLongestPossibleRowFitsTheRowBound) {
  // Longest names the identity can hold and numbers of the most characters %.17g writes.
  std::string planner, sampler;
  for (const auto& [name, spec] : builtin_planners()) planner = name.size() > planner.size() ? name : planner;
  for (const auto& [name, spec] : builtin_samplers()) sampler = name.size() > sampler.size() ? name : sampler;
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
