// The aggregation of runs into the paper's tables (runner/tables.h) and `rrtbench table`, on
// hand-built runs with answers worked out by hand.
#include "shell_run.h"
#include "runner/tables.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "runner/csv.h"
#include "runner/runs_csv.h"
#include "test_support.h"

namespace rrtbench::cli {
namespace {

namespace fs = std::filesystem;
using rrtbench::testing::source_path;

// ---- helpers ----------------------------------------------------------------------------------

struct Metrics {
  bool success = false;
  int tree = 1000;
  double connectivity = 0.5;
  int path_vertices = 0;
  double path_m = 0.0;
};

// The start depends on (task, query) only, as random-query starts do.
RunResult row(const std::string& task, const std::string& sampler, int query, int trial, const Metrics& m) {
  RunResult r;
  r.key = RunKey{task, "base", "rrt", sampler, query, trial};
  r.seed = 1000u * static_cast<unsigned>(query) + static_cast<unsigned>(trial) + 7u;
  r.dim = 3;
  r.start[0] = 0.25 + 0.01 * query;
  r.start[1] = 0.3 + 0.001 * static_cast<double>(task.size());
  r.start[2] = -0.1 * query;
  const int iterations = m.success ? 5000 + trial : 10000;
  r.metrics.assign(run_metrics().size(), 0.0);
  auto set = [&](const char* column, double v) { r.metrics[static_cast<std::size_t>(run_metric_index(column))] = v; };
  set("success", m.success);
  set("iterations", iterations);
  set("tree_vertices", m.tree);
  set("added_vertices", m.tree - 1);
  set("connectivity", m.connectivity);
  set("path_vertices", m.success ? m.path_vertices : 0);
  set("path_length_m", m.success ? m.path_m : 0.0);
  set("collision_checks", 58.0 * iterations);
  set("first_solution_iteration", m.success ? iterations : 0);
  set("first_path_m", m.success ? m.path_m : 0.0);
  set("best_cost", m.success ? 0.5 * m.path_m : 0.0);
  set("time_s", 0.125 + 0.01 * trial);
  return r;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("rrtbench_tables_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string str() const { return path.string(); }
};

// A CSV file (no quoted commas in the cells we look at) as header -> cell maps, one per line.
std::vector<std::map<std::string, std::string>> parse_csv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> out;
  auto split = [](const std::string& s) {
    std::vector<std::string> f;
    std::string cell;
    bool quoted = false;
    for (char c : s) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) {
        f.push_back(cell);
        cell.clear();
      } else cell += c;
    }
    f.push_back(cell);
    return f;
  };
  while (std::getline(in, line)) {
    auto f = split(line);
    if (header.empty()) {
      header = f;
      continue;
    }
    std::map<std::string, std::string> m;
    for (std::size_t i = 0; i < header.size() && i < f.size(); ++i) m[header[i]] = f[i];
    out.push_back(m);
  }
  return out;
}

const std::map<std::string, std::string>& find_row(const std::vector<std::map<std::string, std::string>>& rows,
                                                   const std::map<std::string, std::string>& where) {
  for (const auto& r : rows) {
    bool match = true;
    for (const auto& [k, v] : where) match = match && r.count(k) && r.at(k) == v;
    if (match) return r;
  }
  static const std::map<std::string, std::string> none;
  ADD_FAILURE() << "no row matching " << where.begin()->second;
  return none;
}

double num(const std::map<std::string, std::string>& r, const std::string& column) {
  return std::stod(r.at(column));
}

std::string paper_dir() { return source_path("results/paper"); }

std::string write_runs(const fs::path& dir, std::vector<RunResult> rows, bool sorted = true) {
  fs::create_directories(dir);
  if (sorted) std::sort(rows.begin(), rows.end(), run_order);
  std::string csv = runs_csv_header();
  for (const RunResult& r : rows) csv += to_csv_line(r);
  std::ofstream(dir / "runs.csv", std::ios::binary) << csv;
  return csv;
}

// DIR/run_config.json as reproduce writes it for shard K/N (the fields table compares).
void write_config(const fs::path& dir, const std::string& shard, int seed = 1) {
  fs::create_directories(dir);
  std::ofstream(dir / "run_config.json", std::ios::binary)
      << "{\n  \"plan\": \"p.json\",\n  \"base_seed\": " << seed << ",\n  \"trials\": 3,\n  \"shard\": \"" << shard
      << "\"\n}\n";
}

using CliRun = rrtbench::testing::ShellRun;

CliRun run_exe(const std::string& args) { return rrtbench::testing::run_rrtbench(args); }

// ---- table.csv --------------------------------------------------------------------------------

// Student's t 0.975 quantiles (closed forms for 1 and 2 degrees of freedom, Boost.Math's for 3;
// stats_test checks them against published values).
constexpr double kT1 = 12.706204736174696, kT2 = 4.302652729749464, kT3 = 3.182446305284263;

// task1 uniform: 4 runs, 3 successful. Hand answers: tree density mean 250, sd sqrt(50000/3) =
// 129.0994, half width t(3) x sd / 2 = 205.426; connectivity mean 0.65, half width 0.205426; path
// vertices over the 3 successes 20 (not 15, which would count the failure's 0), half width
// t(2) x 10 / sqrt(3) = 24.8414; success 3/4, Wilson 95% [0.30064, 0.95442].
std::vector<RunResult> four_uniform_runs() {
  return {row("task1", "uniform", 0, 0, {true, 100, 0.5, 10, 0.1}),
          row("task1", "uniform", 0, 1, {false, 200, 0.6, 0, 0.0}),
          row("task1", "uniform", 1, 0, {true, 300, 0.7, 20, 0.2}),
          row("task1", "uniform", 1, 1, {true, 400, 0.8, 30, 0.3})};
}

TEST(Tables, TableCsvHasMeansIntervalsAndWilsonIntervals) {
  TempDir out("table");
  std::vector<RunResult> rows = four_uniform_runs();
  rows.push_back(row("task1", "custom", 0, 0, {false, 900, 0.4}));
  rows.push_back(row("task1", "custom", 1, 0, {false, 700, 0.2}));
  write_tables(rows, paper_dir(), {}, out.str());
  const auto t = parse_csv(read_text(out.path / "table.csv"));
  ASSERT_EQ(t.size(), 2u);
  const auto& u = t[0];
  EXPECT_EQ(u.at("task"), "task1");
  EXPECT_EQ(u.at("sampler"), "uniform");
  EXPECT_EQ(u.at("runs"), "4");
  EXPECT_EQ(u.at("tree_density"), "250");
  EXPECT_NEAR(num(u, "tree_density_ci_low"), 250 - kT3 * std::sqrt(50000.0 / 3) / 2, 1e-3);
  EXPECT_NEAR(num(u, "tree_density_ci_high"), 250 + kT3 * std::sqrt(50000.0 / 3) / 2, 1e-3);
  EXPECT_EQ(u.at("connectivity"), "0.65");
  EXPECT_NEAR(num(u, "connectivity_ci_low"), 0.65 - kT3 * std::sqrt(0.05 / 3) / 2, 1e-5);
  EXPECT_EQ(u.at("path_vertices"), "20");
  EXPECT_NEAR(num(u, "path_vertices_ci_low"), 20 - kT2 * 10 / std::sqrt(3.0), 1e-3);
  EXPECT_NEAR(num(u, "path_vertices_ci_high"), 20 + kT2 * 10 / std::sqrt(3.0), 1e-3);
  EXPECT_EQ(u.at("path_m"), "0.2");
  EXPECT_EQ(u.at("successes"), "3");
  EXPECT_EQ(u.at("success_rate"), "0.75");
  EXPECT_NEAR(num(u, "success_rate_ci_low"), 0.30064, 1e-4);
  EXPECT_NEAR(num(u, "success_rate_ci_high"), 0.95442, 1e-4);
  // No successful run: no path figures; 0 of 2 has the Wilson interval [0, 1.9207/2.9207].
  const auto& c = t[1];
  EXPECT_EQ(c.at("sampler"), "custom");
  EXPECT_EQ(c.at("tree_density"), "800");
  EXPECT_EQ(c.at("successes"), "0");
  EXPECT_EQ(c.at("path_vertices"), "");
  EXPECT_EQ(c.at("path_vertices_ci_low"), "");
  EXPECT_EQ(c.at("path_m_ci_high"), "");
  EXPECT_EQ(c.at("success_rate_ci_low"), "0");
  EXPECT_NEAR(num(c, "success_rate_ci_high"), 0.657620, 1e-5);
}

TEST(Tables, TableRowsAreOrderedByTaskThenThePapersSamplerOrder) {
  TempDir out("order");
  std::vector<RunResult> rows;
  for (const char* task : {"task10", "task2", "fixture"})
    for (const char* sampler : {"custom-joint", "zeta", "uniform", "custom", "goal-bias"})
      rows.push_back(row(task, sampler, 0, 0, {}));
  write_tables(rows, paper_dir(), {}, out.str());
  std::vector<std::string> order;
  for (const auto& r : parse_csv(read_text(out.path / "table.csv"))) order.push_back(r.at("task") + " " + r.at("sampler"));
  const std::vector<std::string> expected = {
      "fixture uniform", "fixture goal-bias", "fixture custom", "fixture custom-joint", "fixture zeta",
      "task2 uniform",   "task2 goal-bias",   "task2 custom",   "task2 custom-joint",   "task2 zeta",
      "task10 uniform",  "task10 goal-bias",  "task10 custom",  "task10 custom-joint",  "task10 zeta"};
  EXPECT_EQ(order, expected);
}

// ---- comparison.csv -----------------------------------------------------------------------------

TEST(Tables, ComparisonListsEveryPaperCellAndWhetherItIsInsideOurInterval) {
  TempDir out("comparison");
  write_tables(four_uniform_runs(), paper_dir(), {}, out.str());
  const auto c = parse_csv(read_text(out.path / "comparison.csv"));
  EXPECT_EQ(c.size(), 9u * 5 + 4u * 5 + 4u * 4);  // task 5's path_m is not compared
  // Connectivity 0.65 [0.4446, 0.8554] holds the paper's 0.83; tree density 250 [44.6, 455.4]
  // does not hold 7041.6; success 0.75 [0.3006, 0.9544] does not hold 0.26.
  const auto& conn = find_row(c, {{"task", "task1"}, {"sampler", "uniform"}, {"metric", "connectivity"}});
  EXPECT_EQ(conn.at("paper"), "0.83");
  EXPECT_EQ(conn.at("ours"), "0.65");
  EXPECT_EQ(conn.at("difference"), "-0.18");
  EXPECT_EQ(conn.at("paper_in_ci"), "true");
  const auto& tree = find_row(c, {{"task", "task1"}, {"sampler", "uniform"}, {"metric", "tree_density"}});
  EXPECT_EQ(tree.at("paper"), "7041.6");
  EXPECT_EQ(tree.at("difference"), "-6791.6");
  EXPECT_EQ(tree.at("paper_in_ci"), "false");
  const auto& success = find_row(c, {{"task", "task1"}, {"sampler", "uniform"}, {"metric", "success_rate"}});
  EXPECT_EQ(success.at("paper_in_ci"), "false");
  EXPECT_NEAR(num(success, "ci_low"), 0.30064, 1e-4);
  // A (task, sampler) without runs: listed, ours empty.
  const auto& none = find_row(c, {{"task", "task1"}, {"sampler", "goal-bias"}, {"metric", "tree_density"}});
  EXPECT_EQ(none.at("paper"), "3718.4");
  EXPECT_EQ(none.at("ours"), "");
  EXPECT_EQ(none.at("paper_in_ci"), "");
  // Task 5's connectivity is the paper's percentage as a fraction.
  EXPECT_EQ(find_row(c, {{"task", "task5"}, {"sampler", "uniform"}, {"metric", "connectivity"}}).at("paper"), "0.0787");
}

// ---- claims -------------------------------------------------------------------------------------

// Three queries x two trials; uniform's tree density is 1000 on every run, custom's per-query
// means are 1000 + d[q], so the per-query differences custom - uniform are exactly d.
std::vector<RunResult> paired(const std::string& task, const std::vector<int>& d) {
  std::vector<RunResult> rows;
  for (int q = 0; q < static_cast<int>(d.size()); ++q) {
    rows.push_back(row(task, "uniform", q, 0, {false, 1000}));
    rows.push_back(row(task, "uniform", q, 1, {false, 1000}));
    rows.push_back(row(task, "custom", q, 0, {false, 1000 + d[q] - 5}));
    rows.push_back(row(task, "custom", q, 1, {false, 1000 + d[q] + 5}));
  }
  return rows;
}

// The index of `column` in table.csv's header.
std::size_t table_header_index(const std::string& table, const std::string& column) {
  const std::vector<std::string> h = split_csv_line(table.substr(0, table.find('\n')), "header");
  return static_cast<std::size_t>(std::find(h.begin(), h.end(), column) - h.begin());
}

Claim density_claim(int task, char direction = '<') {
  return {"X", "custom's trees are smaller", task, "tree_density", "custom", "uniform", direction};
}

TEST(Tables, PairedClaimHolds) {
  // d = -100, -110, -90: mean -100, sd 10, t(2): [-124.841, -75.159], below 0.
  const ClaimResult r = evaluate_claim(paired("task1", {-100, -110, -90}), density_claim(1));
  EXPECT_EQ(r.verdict, "holds");
  EXPECT_EQ(r.n_queries, 3);
  EXPECT_NEAR(r.difference.estimate, -100, 1e-9);
  EXPECT_NEAR(r.difference.lower, -100 - kT2 * 10 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(r.difference.upper, -100 + kT2 * 10 / std::sqrt(3.0), 1e-9);
  // The same differences judged against the opposite claim.
  EXPECT_EQ(evaluate_claim(paired("task1", {-100, -110, -90}), density_claim(1, '>')).verdict, "does not hold");
}

// A run of an older runs.csv without the claim's metric (NaN): no verdict on it, and no number
// in the table, rather than one over the other runs or with the NaN counted.
TEST(Tables, AMetricARunDidNotRecordIsNotRecordedNotJudged) {
  std::vector<RunResult> rows = paired("task1", {-100, -110, -90});
  rows[2].metrics[static_cast<std::size_t>(run_metric_index("tree_vertices"))] = std::numeric_limits<double>::quiet_NaN();
  const ClaimResult r = evaluate_claim(rows, density_claim(1));
  EXPECT_EQ(r.verdict, "not recorded");
  EXPECT_TRUE(std::isnan(r.difference.estimate));
  const std::string claims = claims_csv({density_claim(1)}, {}, rows);
  EXPECT_NE(claims.find(",custom,<,uniform,,,,,,,,not recorded,,,"), std::string::npos) << claims;
  const std::string table = table_csv(rows);
  EXPECT_NE(table.find("task1,base,rrt,custom,6,0,"), std::string::npos) << table;
  const std::size_t custom = table.find("task1,base,rrt,custom,");
  const std::size_t density = table_header_index(table, "tree_density");
  EXPECT_EQ(split_csv_line(table.substr(custom, table.find('\n', custom) - custom), "t").at(density), "") << table;
}

TEST(Tables, PairedClaimDoesNotHold) {
  // d = +100, +110, +90: [75.159, 124.841], entirely above 0 against a claim of "<".
  const ClaimResult r = evaluate_claim(paired("task1", {100, 110, 90}), density_claim(1));
  EXPECT_EQ(r.verdict, "does not hold");
  EXPECT_NEAR(r.difference.lower, 100 - kT2 * 10 / std::sqrt(3.0), 1e-9);
}

TEST(Tables, PairedClaimInconclusive) {
  // d = -100, 50, 20: mean -10, sd 79.37, half width 197.17: the interval holds 0.
  const ClaimResult r = evaluate_claim(paired("task1", {-100, 50, 20}), density_claim(1));
  EXPECT_EQ(r.verdict, "inconclusive");
  EXPECT_NEAR(r.difference.estimate, -10, 1e-9);
  EXPECT_NEAR(r.difference.upper - r.difference.estimate, kT2 * std::sqrt(6300.0) / std::sqrt(3.0), 1e-6);
  // One query gives no interval: inconclusive whatever its difference.
  const ClaimResult one = evaluate_claim(paired("task1", {-100}), density_claim(1));
  EXPECT_EQ(one.verdict, "inconclusive");
  EXPECT_EQ(one.n_queries, 1);
  EXPECT_TRUE(std::isnan(one.difference.lower));
}

TEST(Tables, ClaimWithoutRunsIsNotRun) {
  const ClaimResult r = evaluate_claim(paired("task1", {-100, -110, -90}), density_claim(4));
  EXPECT_EQ(r.verdict, "not run");
  Claim other = density_claim(1);
  other.sampler_b = "goal-bias";  // custom ran, goal-bias did not
  EXPECT_EQ(evaluate_claim(paired("task1", {-100, -110, -90}), other).verdict, "not run");
}

TEST(Tables, SuccessIsZeroOneAndPathMetricsSkipQueriesWithoutASuccessfulRun) {
  std::vector<RunResult> rows = {
      // query 0: custom 1 of 2 (path 50), uniform 2 of 2 (paths 40, 44)
      row("task2", "custom", 0, 0, {true, 1, 0.5, 50, 1.0}), row("task2", "custom", 0, 1, {false}),
      row("task2", "uniform", 0, 0, {true, 1, 0.5, 40, 1.0}), row("task2", "uniform", 0, 1, {true, 1, 0.5, 44, 1.0}),
      // query 1: custom never succeeds -> no path difference
      row("task2", "custom", 1, 0, {false}), row("task2", "custom", 1, 1, {false}),
      row("task2", "uniform", 1, 0, {true, 1, 0.5, 70, 1.0}), row("task2", "uniform", 1, 1, {false}),
      // query 2: both 2 of 2
      row("task2", "custom", 2, 0, {true, 1, 0.5, 60, 1.0}), row("task2", "custom", 2, 1, {true, 1, 0.5, 64, 1.0}),
      row("task2", "uniform", 2, 0, {true, 1, 0.5, 52, 1.0}), row("task2", "uniform", 2, 1, {true, 1, 0.5, 52, 1.0}),
  };
  // Path vertices: query 0: 50 - 42 = 8; query 2: 62 - 52 = 10; mean 9 over 2 queries.
  const ClaimResult p = evaluate_claim(rows, {"P", "", 2, "path_vertices", "custom", "uniform", '>'});
  EXPECT_EQ(p.n_queries, 2);
  EXPECT_NEAR(p.difference.estimate, 9.0, 1e-12);
  EXPECT_NEAR(p.difference.lower, 9.0 - kT1 * 1.0, 1e-9);  // sd sqrt(2), / sqrt(2)
  EXPECT_EQ(p.verdict, "inconclusive");
  // Decided at 3 queries: t(2) * sqrt(2) / sqrt(3) = 3.51 < 9 (at 2, t(1) = 12.71 > 9); 2 trials each.
  EXPECT_EQ(p.queries_to_decide, 3);
  EXPECT_EQ(p.trials_per_query, 2);
  // Success: 0.5 - 1, 0 - 0.5, 1 - 1 = -0.5, -0.5, 0: mean -1/3 over 3 queries.
  const ClaimResult s = evaluate_claim(rows, {"S", "", 2, "success_rate", "custom", "uniform", '>'});
  EXPECT_EQ(s.n_queries, 3);
  EXPECT_NEAR(s.difference.estimate, -1.0 / 3.0, 1e-12);
}

TEST(Tables, ClaimsCsvGivesEachClaimItsVerdictAndThePapersValues) {
  TempDir paper("paper"), out("claims");
  for (const char* f : {"table1.csv", "table2.csv", "table3.csv", "table4.csv"})
    fs::copy_file(fs::path(paper_dir()) / f, paper.path / f);
  std::ofstream(paper.path / "claims.csv")
      << "id,description,task,metric,sampler_a,sampler_b,direction\n"
         "A-t1,\"Smaller trees, as \"\"the text\"\" says\",1,tree_density,custom,uniform,<\n"
         "A-t2,Smaller trees,2,tree_density,custom,uniform,<\n"
         "A-t3,Smaller trees,3,tree_density,custom,uniform,<\n"
         "A-t4,Smaller trees,4,tree_density,custom,uniform,<\n"
         "B-t1,GB beats C,1,tree_density,goal-bias,custom,<\n";
  std::vector<RunResult> rows = paired("task1", {-100, -110, -90});
  for (const RunResult& r : paired("task2", {100, 110, 90})) rows.push_back(r);
  for (const RunResult& r : paired("task3", {-100, 50, 20})) rows.push_back(r);
  write_tables(rows, paper.str(), {}, out.str());
  const std::string text = read_text(out.path / "claims.csv");
  const auto c = parse_csv(text);
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0].at("id"), "A-t1");
  EXPECT_EQ(c[0].at("task"), "task1");
  EXPECT_EQ(c[0].at("verdict"), "holds");
  EXPECT_EQ(c[0].at("n_queries"), "3");
  EXPECT_EQ(c[0].at("estimate"), "-100");
  EXPECT_EQ(c[0].at("paper_a"), "4152.63");
  EXPECT_EQ(c[0].at("paper_b"), "7041.6");
  EXPECT_EQ(c[0].at("paper_agrees"), "true");
  EXPECT_NE(text.find("\"Smaller trees, as \"\"the text\"\" says\""), std::string::npos);  // quoted back
  EXPECT_EQ(c[1].at("verdict"), "does not hold");
  EXPECT_EQ(c[2].at("verdict"), "inconclusive");
  EXPECT_EQ(c[3].at("verdict"), "not run");
  EXPECT_EQ(c[3].at("n_queries"), "");
  EXPECT_EQ(c[3].at("queries_to_decide"), "");
  EXPECT_EQ(c[0].at("queries_to_decide"), "2");  // -100, -110, -90: decided at any size
  EXPECT_EQ(c[3].at("estimate"), "");
  EXPECT_EQ(c[4].at("verdict"), "not run");
  EXPECT_EQ(c[4].at("paper_agrees"), "true");  // 3718.40 < 4152.63
}

TEST(Tables, QueriesThatStartFromDifferentStatesCannotBePaired) {
  TempDir out("starts");
  std::vector<RunResult> rows = paired("task1", {1, 2});
  rows.back().start[1] += 1e-9;
  try {
    write_tables(rows, paper_dir(), {}, out.str());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("task1 base rrt uniform query 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot be paired"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out.path / "table.csv"));
}

// ---- the paper's files ----------------------------------------------------------------------------

TEST(PaperFiles, TablesHoldEveryCellTypedFromThePaper) {
  const auto cells = read_paper_tables(paper_dir());
  EXPECT_EQ(cells.size(), 81u);
  std::map<std::string, double> v;
  for (const auto& c : cells) v[std::to_string(c.task) + " " + c.sampler + " " + c.metric] = c.value;
  EXPECT_EQ(v.at("1 uniform tree_density"), 7041.60);
  EXPECT_EQ(v.at("2 custom tree_density"), 570.26);
  EXPECT_EQ(v.at("3 goal-bias path_vertices"), 144.74);
  EXPECT_EQ(v.at("4 custom-joint success_rate"), 0.46);
  EXPECT_EQ(v.at("4 custom connectivity"), 0.73);
  EXPECT_EQ(v.at("5 custom connectivity"), 0.1488);  // printed 14.88
  EXPECT_EQ(v.at("5 custom-joint tree_density"), 201.86);
  EXPECT_EQ(v.count("5 uniform path_m"), 0u);  // the paper repeats the vertex count there
}

TEST(PaperFiles, EveryClaimNamesPaperCellsAndTheClaimsTheTablesContradictAreKnown) {
  const auto cells = read_paper_tables(paper_dir());
  std::map<std::tuple<int, std::string, std::string>, double> v;
  for (const auto& c : cells) v[{c.task, c.sampler, c.metric}] = c.value;
  const auto claims = read_claims(paper_dir() + "/claims.csv");
  EXPECT_GE(claims.size(), 48u);
  std::set<std::string> contradicted;
  for (const Claim& c : claims) {
    ASSERT_TRUE(v.count({c.task, c.sampler_a, c.metric})) << c.id;
    ASSERT_TRUE(v.count({c.task, c.sampler_b, c.metric})) << c.id;
    EXPECT_NE(c.description.find('\''), std::string::npos) << c.id << ": cite the paper";
    const double a = v.at({c.task, c.sampler_a, c.metric}), b = v.at({c.task, c.sampler_b, c.metric});
    if (!(c.direction == '>' ? a > b : a < b)) contradicted.insert(c.id);
  }
  // The text states averages over tasks 1-3, and a few of its task-4 sentences disagree with its
  // own table; every other claim agrees with the paper's figures.
  const std::set<std::string> expected = {"T13-density-C-lt-GB-t1",      "T13-connectivity-C-gt-GB-t2",
                                          "T13-connectivity-C-gt-GB-t3", "T13-pathvertices-C-gt-GB-t1",
                                          "T4-connectivity-C-lt-U",      "T4-connectivity-Cstar-lt-U",
                                          "T4-density-Cstar-lt-GB"};
  EXPECT_EQ(contradicted, expected);
}

TEST(PaperFiles, CollectionCsvAgreesWithScriptsCollectionTable) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  TempDir out("collection");
  std::vector<std::string> files;
  for (int t = 1; t <= 5; ++t) files.push_back(source_path("results/distributions/task" + std::to_string(t) + ".json"));
  write_tables({}, paper_dir(), files, out.str());
  std::string cmd = "/usr/bin/python3 " + source_path("scripts/collection_table.py") + " " + paper_dir() + "/table1.csv " +
                    (out.path / "script.csv").string();
  for (const auto& f : files) cmd += " " + f;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::string script = read_text(out.path / "script.csv");
  script.erase(std::remove(script.begin(), script.end(), '\r'), script.end());  // csv module's CRLF
  EXPECT_EQ(read_text(out.path / "collection.csv"), script);
}

// ---- rrtbench table -------------------------------------------------------------------------------

std::vector<RunResult> experiment() {
  std::vector<RunResult> rows;
  int k = 0;
  for (const char* task : {"task1", "task4"})
    for (const char* sampler : {"uniform", "custom", "custom-joint"})
      for (int q = 0; q < 4; ++q)
        for (int t = 0; t < 3; ++t, ++k) {
          const bool ok = (k * 7 + q) % 3 != 0;
          rows.push_back(row(task, sampler, q, t, {ok, 2000 + (k * 37) % 900, 0.6 + 0.01 * (k % 13), 80 + k % 17, 0.9 + 0.013 * (k % 11)}));
        }
  return rows;
}

void copy_distribution(const fs::path& dir, int task) {
  fs::create_directories(dir / "distributions");
  const std::string name = "task" + std::to_string(task) + ".json";
  fs::copy_file(source_path("results/distributions/" + name), dir / "distributions" / name,
                fs::copy_options::overwrite_existing);
}

TEST(TableCommand, MergedShardsGiveTheTablesOfTheUnsplitRunsByteForByte) {
  TempDir work("merge");
  const std::vector<RunResult> all = experiment();
  const std::string full_csv = write_runs(work.path / "full", all);
  copy_distribution(work.path / "full", 1);
  copy_distribution(work.path / "full", 4);
  std::vector<RunResult> a, b;
  for (std::size_t i = 0; i < all.size(); ++i) (i % 2 ? b : a).push_back(all[i]);
  std::reverse(b.begin(), b.end());
  write_runs(work.path / "a", a);
  write_runs(work.path / "b", b, /*sorted=*/false);
  copy_distribution(work.path / "a", 1);
  copy_distribution(work.path / "b", 1);  // in both shards, identical
  copy_distribution(work.path / "b", 4);
  write_config(work.path / "a", "1/2");
  write_config(work.path / "b", "2/2");

  const std::string paper = " --paper " + paper_dir();
  const CliRun f = run_exe("table " + (work.path / "full").string() + " --out " + (work.path / "out_full").string() + paper);
  ASSERT_EQ(f.status, 0) << f.err;
  const CliRun m = run_exe("table " + (work.path / "a").string() + " " + (work.path / "b").string() + " --out " +
                           (work.path / "out_merged").string() + paper);
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_NE(m.out.find("\"runs\":" + std::to_string(all.size())), std::string::npos) << m.out;
  for (const char* file : {"runs.csv", "table.csv", "comparison.csv", "claims.csv", "collection.csv",
                           "distributions/task1.json", "distributions/task4.json"}) {
    const std::string x = read_text(work.path / "out_full" / file), y = read_text(work.path / "out_merged" / file);
    EXPECT_FALSE(x.empty()) << file;
    EXPECT_EQ(x, y) << file;
  }
  EXPECT_EQ(read_text(work.path / "out_merged" / "runs.csv"), full_csv);
  const std::string manifest = read_text(work.path / "out_merged" / "manifest.json");
  EXPECT_NE(manifest.find("\n  ],\n  \"runs_csv_version\": " + std::to_string(runs_csv_version()) + "\n}\n"),
            std::string::npos)
      << "the version, after the inputs: " << manifest;
  // The tables are about these runs: some claims are judged, task 4's collection row is there.
  const auto claims = parse_csv(read_text(work.path / "out_merged" / "claims.csv"));
  EXPECT_TRUE(std::any_of(claims.begin(), claims.end(), [](const auto& r) { return r.at("verdict") != "not run"; }));
  const auto collection = parse_csv(read_text(work.path / "out_merged" / "collection.csv"));
  ASSERT_EQ(collection.size(), 2u);
  EXPECT_EQ(collection[1].at("task"), "4");
  // The merge taken alone again gives the same; written over itself, it is refused.
  const CliRun again = run_exe("table " + (work.path / "out_merged").string() + " --out " + (work.path / "again").string() + paper);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(read_text(work.path / "again" / "claims.csv"), read_text(work.path / "out_merged" / "claims.csv"));
  const CliRun in_place = run_exe("table " + (work.path / "out_merged").string() + " --out " + (work.path / "out_merged/").string() + paper);
  EXPECT_EQ(in_place.status, 2);
  EXPECT_NE(in_place.err.find("is also an input"), std::string::npos) << in_place.err;
  EXPECT_EQ(read_text(work.path / "out_merged" / "runs.csv"), full_csv);
}

TEST(TableCommand, ARunInTwoShardsIsAnErrorNamingItsKey) {
  TempDir work("dup");
  const std::vector<RunResult> all = experiment();
  const std::vector<RunResult> a(all.begin(), all.begin() + 10), b(all.begin() + 9, all.end());  // row 9 in both
  write_runs(work.path / "a", a);
  write_runs(work.path / "b", b);
  write_config(work.path / "a", "1/2");
  write_config(work.path / "b", "2/2");
  const std::string out = (work.path / "out").string();
  const CliRun r = run_exe("table " + (work.path / "a").string() + " " + (work.path / "b").string() + " --out " + out);
  EXPECT_EQ(r.status, 2);
  const std::string key = all[9].key.text() + " appears twice";
  EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("identical rows"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // The same key with another result.
  std::vector<RunResult> c = {all[9]};
  c[0].metrics[static_cast<std::size_t>(run_metric_index("tree_vertices"))] += 1;
  write_runs(work.path / "c", c);
  write_config(work.path / "c", "2/2");
  const CliRun r2 = run_exe("table " + (work.path / "a").string() + " " + (work.path / "c").string() + " --out " + out);
  EXPECT_EQ(r2.status, 2);
  EXPECT_NE(r2.err.find(key), std::string::npos) << r2.err;
  EXPECT_NE(r2.err.find("different results"), std::string::npos) << r2.err;
  EXPECT_FALSE(fs::exists(out));
  // The same run with another time only: the same run done twice, and said so.
  c = {all[9]};
  c[0].metrics[static_cast<std::size_t>(run_metric_index("time_s"))] += 1;
  write_runs(work.path / "c", c);
  const CliRun r3 = run_exe("table " + (work.path / "a").string() + " " + (work.path / "c").string() + " --out " + out);
  EXPECT_EQ(r3.status, 2);
  EXPECT_NE(r3.err.find(key), std::string::npos) << r3.err;
  EXPECT_NE(r3.err.find("the rows differ only in the timing columns (time_s): the same run done twice"), std::string::npos)
      << r3.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(TableCommand, DistributionsThatDifferForOneTaskAreAnError) {
  TempDir work("dist");
  const std::vector<RunResult> all = experiment();
  write_runs(work.path / "a", {all.begin(), all.begin() + 10});
  write_runs(work.path / "b", {all.begin() + 10, all.end()});
  copy_distribution(work.path / "a", 1);
  copy_distribution(work.path / "b", 1);
  write_config(work.path / "a", "1/2");
  write_config(work.path / "b", "2/2");
  std::string text = read_text(work.path / "b" / "distributions" / "task1.json");
  const auto at = text.find("\"base_seed\":1,");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "\"base_seed\":2,");
  std::ofstream(work.path / "b" / "distributions" / "task1.json", std::ios::binary) << text;
  const std::string out = (work.path / "out").string();
  const CliRun r = run_exe("table " + (work.path / "a").string() + " " + (work.path / "b").string() + " --out " + out +
                           " --paper " + paper_dir());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("the distributions for task1 differ"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// A missing shard, a shard twice, shards of another configuration, a directory that says
// nothing of what it holds among several: each named, nothing written.
TEST(TableCommand, TheInputsMustBeExactlyTheShardsOfOneConfiguration) {
  TempDir work("shards");
  const std::vector<RunResult> all = experiment();
  std::vector<std::vector<RunResult>> shard(3);
  for (std::size_t i = 0; i < all.size(); ++i) shard[i % 3].push_back(all[i]);
  for (int k = 1; k <= 3; ++k) {
    write_runs(work.path / ("s" + std::to_string(k)), shard[k - 1]);
    write_config(work.path / ("s" + std::to_string(k)), std::to_string(k) + "/3");
  }
  write_runs(work.path / "seed2", shard[2]);
  write_config(work.path / "seed2", "3/3", 2);
  write_runs(work.path / "copy1", shard[0]);
  write_config(work.path / "copy1", "1/3");
  write_runs(work.path / "bare", shard[2]);
  auto dir = [&](const char* name) { return " " + (work.path / name).string(); };
  const std::string out = (work.path / "out").string();
  struct Case {
    std::string inputs, message;
  };
  for (const Case& c : {Case{dir("s1") + dir("s2"), "shard 3/3 of this configuration not given"},
                        Case{dir("s2"), "shards 1/3, 3/3 of this configuration not given"},
                        Case{dir("s1") + dir("copy1") + dir("s2") + dir("s3"), "shard 1/3 is given twice: "},
                        Case{dir("s1") + dir("s2") + dir("seed2"), "are not shards of one configuration: their "
                                                                    "run_config.json differ in base_seed (1 vs 2)"},
                        Case{dir("s1") + dir("s2") + dir("bare"), "/bare: no run_config.json"},
                        Case{dir("s1") + dir("s2") + dir("s3") + " --out" + dir("s2"), "is also an input"}}) {
    const CliRun r = run_exe("table" + c.inputs + (c.inputs.find("--out") == std::string::npos ? " --out " + out : ""));
    EXPECT_EQ(r.status, 2) << c.inputs;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.inputs << "\nstderr: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.inputs;
  }
  EXPECT_FALSE(fs::exists(work.path / "s2" / "table.csv"));
  const CliRun all3 = run_exe("table" + dir("s3") + dir("s1") + dir("s2") + " --out " + out + " --paper " + paper_dir());
  ASSERT_EQ(all3.status, 0) << all3.err;
  EXPECT_NE(all3.out.find("\"runs\":" + std::to_string(all.size())), std::string::npos) << all3.out;
  // A single directory without run_config.json (older results) is taken alone.
  const CliRun bare = run_exe("table" + dir("bare") + " --out " + (work.path / "out_bare").string() + " --paper " + paper_dir());
  EXPECT_EQ(bare.status, 0) << bare.err;
}

// Shards started from two checkouts (or two mounts of one) name their plan and scenarios by other
// paths; their contents, in plan_hash and scenario_hash, are what must agree.
TEST(TableCommand, ShardsAreComparedByContentNotByThePathsTheyWereStartedFrom) {
  TempDir work("paths");
  const std::vector<RunResult> all = experiment();
  auto shard_with = [&](const std::string& name, const std::string& shard, const std::string& checkout,
                        const std::string& scenario_hash) {
    const fs::path dir = work.path / name;
    write_runs(dir, shard == "1/2" ? std::vector<RunResult>(all.begin(), all.begin() + 10)
                                   : std::vector<RunResult>(all.begin() + 10, all.end()));
    std::ofstream(dir / "run_config.json", std::ios::binary)
        << R"({"plan": ")" << checkout << R"(/scenarios/experiments/paper.json", "plan_hash": "ab12", "base_seed": 1, )"
        << R"("trials": 3, "draw": "alias", "planners": ["rrt"], "shard": ")" << shard << R"(", "tasks": [)"
        << R"({"task": 1, "scenario": ")" << checkout << R"(/scenarios/task1.json", "scenario_hash": ")" << scenario_hash
        << R"(", "queries": 4, "samplers": ["uniform"]}]})";
    return " " + dir.string();
  };
  const std::string a = shard_with("a", "1/2", "/home/me/rrtbench", "cd34");
  const std::string b = shard_with("b", "2/2", "/scratch/me/rrtbench", "cd34");
  const std::string edited = shard_with("edited", "2/2", "/scratch/me/rrtbench", "ef56");
  const CliRun r = run_exe("table" + a + b + " --out " + (work.path / "out").string() + " --paper " + paper_dir());
  EXPECT_EQ(r.status, 0) << r.err;
  const CliRun e = run_exe("table" + a + edited + " --out " + (work.path / "out_edited").string() + " --paper " + paper_dir());
  EXPECT_EQ(e.status, 2);
  EXPECT_NE(e.err.find("differ in tasks/0/scenario_hash (\"cd34\" vs \"ef56\")"), std::string::npos) << e.err;
}

// A long list of missing shards is cut short in the message.
TEST(TableCommand, ManyMissingShardsAreCountedNotAllListed) {
  TempDir work("missing");
  write_runs(work.path / "s1", experiment());
  write_config(work.path / "s1", "1/13");
  const CliRun r = run_exe("table " + (work.path / "s1").string() + " --out " + (work.path / "out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("shards 2/13, 3/13, 4/13, 5/13, 6/13, 7/13, 8/13, 9/13, 10/13, 11/13 and 2 more of this "
                       "configuration not given"),
            std::string::npos)
      << r.err;
}

// A distribution without a field the tables need is named in words, not as a JSON library error.
TEST(TableCommand, ADistributionLackingAFieldSaysWhich) {
  TempDir work("field");
  write_runs(work.path / "a", experiment());
  copy_distribution(work.path / "a", 1);
  const fs::path file = work.path / "a" / "distributions" / "task1.json";
  nlohmann::json d = nlohmann::json::parse(read_text(file));
  d.erase("m");
  std::ofstream(file, std::ios::binary) << d.dump();
  const CliRun r = run_exe("table " + (work.path / "a").string() + " --out " + (work.path / "out").string() +
                           " --paper " + paper_dir());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("task1.json: /m: missing"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
  d.erase("scenario");
  std::ofstream(file, std::ios::binary) << d.dump();
  const CliRun s = run_exe("table " + (work.path / "a").string() + " --out " + (work.path / "out").string() +
                           " --paper " + paper_dir());
  EXPECT_EQ(s.status, 2);
  EXPECT_NE(s.err.find("no \"scenario\""), std::string::npos) << s.err;
  EXPECT_EQ(s.err.find("json.exception"), std::string::npos) << s.err;
}

TEST(TableCommand, UsageAndInputErrorsExitTwo) {
  TempDir work("usage");
  write_runs(work.path / "a", experiment());
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {Case{"table --out " + work.str() + "/o", "table needs at least one experiment directory"},
                        Case{"table " + work.str() + "/a", "missing required option --out"},
                        Case{"table " + work.str() + "/a --out " + work.str() + "/o --bogus 1", "unknown option --bogus"},
                        Case{"table " + work.str() + "/nope --out " + work.str() + "/o", "/nope: not a directory"},
                        Case{"table " + work.str() + "/a --out " + work.str() + "/o --paper " + work.str(),
                             "/table2.csv: cannot open file"}}) {
    const CliRun r = run_exe(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
  EXPECT_FALSE(fs::exists(work.path / "o" / "runs.csv"));
}

}  // namespace
}  // namespace rrtbench::cli
