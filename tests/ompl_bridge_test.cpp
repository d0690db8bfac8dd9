// rrtbench-ompl's adapters and planner against rrtbench's core (built only with OMPL).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include <ompl/base/PlannerStatus.h>
#include <ompl/base/ScopedState.h>
#include <ompl/control/spaces/DiscreteControlSpace.h>
#include <ompl/util/Console.h>

#include "core/planning/rrt.h"
#include "core/run_metrics/run_metric.h"
#include "core/samplers/goal_bias_sampler.h"
#include "core/samplers/uniform_sampler.h"
#include "ompl_bridge/msl_select_input.h"
#include "ompl_bridge/ompl_planner.h"
#include "ompl_bridge/space_information.h"
#include "ompl_bridge/state_space.h"
#include "runner/csv.h"
#include "runner/ompl_log.h"
#include "runner/runs_csv.h"
#include "tests/shell_run.h"
#include "tests/test_support.h"

namespace rrtbench {
namespace {

using omplbridge::from_state;
using omplbridge::OmplOptions;
using omplbridge::OmplPlanner;
using omplbridge::SuccessRule;
using omplbridge::to_state;
using testing::load_or_die;
namespace oc = ompl::control;

struct Task {
  Scenario scenario;
  ScenarioSetup setup;
  Problem problem;
  explicit Task(const std::string& file) : scenario(load_or_die(file)), setup(build_setup(scenario)) {
    problem = setup.problem(scenario);
  }
  OmplOptions options(SuccessRule rule = SuccessRule::kMslNearestVertex) const {
    return {.step_s = scenario.model.step.step_s, .rule = rule};
  }
};

class OmplBridge : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

/// A state drawn over the bounds widened by 10% on every side, so some fall outside them.
State draw_wide(const StateSpace& space, Rng& rng) {
  State s{};
  for (int i = 0; i < space.dim; ++i) {
    const double w = space.upper[i] - space.lower[i];
    s[i] = space.is_angle[i] ? rng.uniform(-std::numbers::pi, std::numbers::pi)
                             : rng.uniform(space.lower[i] - 0.1 * w, space.upper[i] + 0.1 * w);
  }
  return s;
}

TEST_F(OmplBridge, PropagatorDistanceAndValidityAgreeWithCoreOnRandomStates) {
  for (const char* file : {"scenarios/task1.json", "scenarios/task4.json", "scenarios/task5.json"}) {
    SCOPED_TRACE(file);
    Task t(file);
    auto si = omplbridge::make_space_information(t.problem, t.scenario.model.step.step_s);
    const int dim = t.scenario.space.dim;
    ompl::base::ScopedState<> a(si), b(si), end(si);
    oc::Control* c = si->allocControl();
    Rng rng(11);
    int valid = 0, invalid = 0;
    for (int k = 0; k < 400; ++k) {
      const State x = draw_wide(t.scenario.space, rng), y = draw_wide(t.scenario.space, rng);
      from_state(x, a.get(), dim);
      from_state(y, b.get(), dim);
      EXPECT_EQ(si->distance(a.get(), b.get()), t.setup.metric(x, y));
      const bool ok = state_valid(t.problem, x);
      EXPECT_EQ(si->isValid(a.get()), ok) << "state " << k;
      (ok ? valid : invalid)++;
      for (int i = 0; i < t.setup.model->input_count(); i += 7) {
        c->as<oc::DiscreteControlSpace::ControlType>()->value = i;
        si->propagate(a.get(), c, 1, end.get());
        EXPECT_EQ(to_state(end.get(), dim), t.setup.model->propagate(x, i)) << "state " << k << " input " << i;
      }
    }
    // Both outcomes occur, so the agreement says something about each.
    EXPECT_GT(valid, 40);
    EXPECT_GT(invalid, 40);
    si->freeControl(c);
  }
}

TEST_F(OmplBridge, SelectInputAgreesWithRrtOnRandomPairs) {
  for (const char* file : {"scenarios/task2.json", "scenarios/task5.json"}) {
    SCOPED_TRACE(file);
    Task t(file);
    auto si = omplbridge::make_space_information(t.problem, t.scenario.model.step.step_s);
    const int dim = t.scenario.space.dim;
    omplbridge::LoopCounters counters;
    omplbridge::MslSelectInput select(si.get(), t.setup.model->input_count(), &counters, nullptr);
    Rrt rrt(t.problem);
    UniformSampler uniform(t.scenario.space);
    ompl::base::ScopedState<> from(si), to(si);
    oc::Control* c = si->allocControl();
    Rng rng(5);
    int extended = 0, refused = 0;
    std::int64_t checks = 0;
    for (int k = 0; k < 300; ++k) {
      State x_near;
      do x_near = uniform.sample(rng);
      while (!state_valid(t.problem, x_near));
      // Every tenth pair asks for x_near itself, which no input can bring strictly closer.
      const State x_rand = k % 10 == 0 ? x_near : uniform.sample(rng);
      State x_new{};
      const int input = rrt.select_input(x_near, x_rand, &x_new, &checks);
      from_state(x_near, from.get(), dim);
      from_state(x_rand, to.get(), dim);
      const unsigned steps = select.sampleTo(c, from.get(), to.get());
      ASSERT_EQ(steps, input >= 0 ? 1u : 0u) << "pair " << k;
      if (input >= 0) {
        EXPECT_EQ(c->as<oc::DiscreteControlSpace::ControlType>()->value, input);
        EXPECT_EQ(to_state(to.get(), dim), x_new);
        ++extended;
      } else {
        ++refused;
      }
      ASSERT_EQ(counters.collision_checks, checks) << "pair " << k;
    }
    EXPECT_EQ(counters.iterations, 300);
    EXPECT_EQ(counters.extensions, extended);
    EXPECT_GT(extended, 30);
    EXPECT_GT(refused, 0);
    si->freeControl(c);
  }
}

TEST_F(OmplBridge, RrtbenchDrawsGrowRrtbenchsTreeOnEveryTask) {
  // control::RRT with the same x_rand, SelectInput, GNAT's exact nearest vertex and MSL's goal
  // test must grow the very tree rrtbench grows, vertex by vertex.
  int successes = 0;
  for (int task = 1; task <= 5; ++task) {
    Task t("scenarios/task" + std::to_string(task) + ".json");
    t.problem.max_iterations = 4000;
    Rrt rrt(t.problem);
    OmplPlanner ompl(t.problem, t.options());
    GoalBiasSampler sampler(t.scenario.space, t.scenario.goal, t.scenario.planner.goal_bias);
    for (std::uint64_t seed : {1, 2, 3}) {
      SCOPED_TRACE("task " + std::to_string(task) + " seed " + std::to_string(seed));
      Rng a(seed), b(seed);
      const PlanOutcome ours = rrt.plan(t.problem.start, sampler, a);
      const PlanOutcome theirs = ompl.plan(sampler, b);
      testing::expect_same_run(ours, theirs);
      MetricValues m_ours = compute_run_metrics(t.problem, rrt.tree(), ours);
      MetricValues m_theirs = compute_run_metrics(t.problem, ompl.tree(), theirs);
      m_ours[static_cast<std::size_t>(run_metric_index("time_s"))] = 0.0;
      m_theirs[static_cast<std::size_t>(run_metric_index("time_s"))] = 0.0;
      EXPECT_EQ(m_ours, m_theirs);
      ASSERT_EQ(ompl.tree().size(), rrt.tree().size());
      EXPECT_EQ(testing::tree_hash(ompl.tree()), testing::tree_hash(rrt.tree()));
      successes += ours.success ? 1 : 0;
    }
  }
  EXPECT_GT(successes, 0);  // the comparison covers the goal test's stop, not only the budget's
}

TEST_F(OmplBridge, OmplSamplingPlansTask3AndItsTreesAreMadeOfValidSteps) {
  Task t("scenarios/task3.json");
  OmplPlanner ompl(t.problem, t.options());
  int successes = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const PlanOutcome r = ompl.plan(seed, 0.0);
    const Tree& tree = ompl.tree();
    ASSERT_EQ(tree.size(), metric_value(compute_run_metrics(t.problem, tree, r), "tree_vertices"));
    for (int v = 1; v < tree.size(); ++v) {
      ASSERT_EQ(tree.state[v], t.setup.model->propagate(tree.state[tree.parent[v]], tree.input[v]));
      ASSERT_TRUE(state_valid(t.problem, tree.state[v]));
    }
    if (!r.success) continue;
    ++successes;
    EXPECT_EQ(r.path.back(), r.goal_vertex);
    for (std::size_t i = 1; i < r.path.size(); ++i) EXPECT_EQ(tree.parent[r.path[i]], r.path[i - 1]);
    EXPECT_TRUE(within_tolerance(t.scenario.space, tree.state[r.goal_vertex], t.scenario.goal,
                                 t.scenario.planner.goal_tolerance));
  }
  // U-PDF solves task 3 about half the time (0.52 over 200 runs): fewer than 2 of 12 has
  // probability 0.003 at that rate.
  EXPECT_GE(successes, 2);
}

TEST_F(OmplBridge, RunsReplayAloneWhateverRanBefore) {
  Task t("scenarios/task2.json");
  t.problem.max_iterations = 3000;
  OmplPlanner busy(t.problem, t.options());
  (void)busy.plan(7, 0.05);
  const PlanOutcome after = busy.plan(8, 0.05);
  OmplPlanner fresh(t.problem, t.options());
  testing::expect_same_run(fresh.plan(8, 0.05), after);
  EXPECT_NE(fresh.plan(9, 0.05).collision_checks, after.collision_checks);  // the seed matters
}

TEST_F(OmplBridge, AnyVertexRuleStopsNoLaterThanMslsRule) {
  // With the same draws both rules grow the same tree until the first stops; MSL's stop (the new
  // nearest vertex is within tolerance) is also a stop for "any vertex within tolerance".
  // Task 5: a 6-D tolerance box and a weighted metric, where the two rules part most often.
  Task t("scenarios/task5.json");
  OmplPlanner msl(t.problem, t.options());
  OmplPlanner any(t.problem, t.options(SuccessRule::kAnyVertexWithinTolerance));
  UniformSampler sampler(t.scenario.space);
  int earlier = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    Rng a(seed), b(seed);
    const PlanOutcome m = msl.plan(sampler, a), n = any.plan(sampler, b);
    EXPECT_LE(n.iterations, m.iterations) << "seed " << seed;
    EXPECT_GE(n.success, m.success) << "seed " << seed;
    earlier += n.iterations < m.iterations ? 1 : 0;
  }
  EXPECT_GT(earlier, 0);  // the rules do differ on this task
}

// The executable: the same record and tree files as rrtbench's `plan`, and clear usage errors.
using testing::run_shell;
const std::string kOmplExe = RRTBENCH_OMPL_EXE;
const std::string kTask2 = testing::source_path("scenarios/task2.json");

TEST(OmplCli, PlanPrintsRrtbenchsRecordAndTree) {
  const auto dir = std::filesystem::temp_directory_path() / "rrtbench_ompl_cli";
  std::filesystem::create_directories(dir);
  const std::string args = "plan --scenario " + kTask2 + " --sampler goal-bias --seed 4 --tree-out ";
  const auto ours = testing::run_rrtbench(args + (dir / "a.csv").string());
  const auto theirs = run_shell(kOmplExe + " " + args + (dir / "b.csv").string() + " --sampling rrtbench");
  ASSERT_EQ(ours.status, 0) << ours.err;
  ASSERT_EQ(theirs.status, 0) << theirs.err;
  nlohmann::json a = testing::record_without_time(ours.out), b = testing::record_without_time(theirs.out);
  // The record names the OMPL planner that ran (a registered planner); all else is rrt's.
  EXPECT_EQ(b["planner"], "ompl-rrt-same-draws");
  EXPECT_EQ(b["implementation"], "ompl::control::RRT (OMPL 1.5.2)");
  EXPECT_EQ(b["sampling"], "rrtbench");
  for (const char* key : {"implementation", "sampling", "planner"}) b.erase(key);
  a.erase("planner");
  EXPECT_EQ(a, b);
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(slurp(dir / "a.csv"), slurp(dir / "b.csv"));
  EXPECT_GT(slurp(dir / "a.csv").size(), 1000u);

  const auto native = run_shell(kOmplExe + " plan --scenario " + kTask2 + " --sampler uniform --seed 4");
  ASSERT_EQ(native.status, 0) << native.err;
  const nlohmann::json n = nlohmann::json::parse(native.out);
  EXPECT_EQ(n["sampling"], "ompl");
  EXPECT_EQ(n["success_rule"], "msl_nearest_vertex");
  for (const auto& [key, value] : a.items()) EXPECT_TRUE(n.contains(key)) << key;
  std::filesystem::remove_all(dir);
}

TEST(OmplCli, LearnedSamplersPlanTheSameWithRrtbenchsDraws) {
  const std::string dist = testing::source_path("results/distributions/task2.json");
  for (const char* sampler : {"custom", "custom-joint"}) {
    const std::string args = "plan --scenario " + kTask2 + " --sampler " + sampler + " --distribution " + dist +
                             " --draw rejection --seed 3 --max-iterations 3000";
    const auto ours = testing::run_rrtbench(args);
    const auto theirs = run_shell(kOmplExe + " " + args + " --sampling rrtbench");
    ASSERT_EQ(ours.status, 0) << ours.err;
    ASSERT_EQ(theirs.status, 0) << theirs.err;
    nlohmann::json a = testing::record_without_time(ours.out), b = testing::record_without_time(theirs.out);
    EXPECT_EQ(b["planner"], "ompl-rrt-same-draws");
    for (const char* key : {"implementation", "sampling", "planner"}) b.erase(key);
    a.erase("planner");
    EXPECT_EQ(a, b) << sampler;
    EXPECT_EQ(b["draw"], "rejection");
  }
}

TEST(OmplCli, StartAtTheGoalSucceedsWithoutIterating) {
  const std::string goal = "--start 1.05,0.3,0";
  const auto r = run_shell(kOmplExe + " plan --scenario " + testing::source_path("scenarios/task1.json") +
                           " --sampler uniform " + goal);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["success"], true);
  EXPECT_EQ(j["iterations"], 0);
  EXPECT_EQ(j["path_vertices"], 1);
}

TEST(OmplCli, BadArgumentsExitTwoWithTheReason) {
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {
           Case{"plan --scenario " + kTask2 + " --sampler custom --distribution x.json", "needs --sampling rrtbench"},
           Case{"plan --scenario " + kTask2 + " --sampler uniform --sampling mine", "--sampling: \"mine\""},
           Case{"plan --scenario " + kTask2 + " --sampler uniform --success-rule first", "--success-rule: \"first\""},
           Case{"plan --scenario /nonexistent.json --sampler uniform", "/nonexistent.json: /: cannot open file"},
           Case{"compare --out /tmp/x", "expected one or more scenario files"},
           Case{"fly", "unknown command \"fly\""},
       }) {
    const auto r = run_shell(kOmplExe + " " + c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
}

TEST(OmplCli, CompareWritesItsTablesAndFindsTheSameTrees) {
  const auto dir = std::filesystem::temp_directory_path() / "rrtbench_ompl_compare";
  std::filesystem::remove_all(dir);
  const auto r = run_shell(kOmplExe + " compare " + kTask2 + " --trials 3 --max-iterations 800 --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"runs.csv", "summary.csv", "summary.md", "metrics.json", "manifest.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  // runs.csv is rrtbench's schema: `rrtbench table` and the scripts read it as they read ours.
  const std::vector<cli::RunResult> runs = cli::read_runs_csv((dir / "runs.csv").string());
  ASSERT_EQ(runs.size(), 9u);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(runs[3 * c].seed, runs[0].seed);
  EXPECT_EQ(runs[0].key.planner, "rrt");
  EXPECT_EQ(runs[3].key.planner, "ompl-rrt");
  EXPECT_EQ(runs[6].key.planner, "ompl-rrt-same-draws");
  const cli::CsvFile summary = cli::read_csv((dir / "summary.csv").string());
  ASSERT_EQ(summary.rows.size(), 3u);
  const int same = summary.column("same_tree_runs"), planner = summary.column("planner");
  EXPECT_EQ(summary.rows[2][planner], "ompl-rrt-same-draws");
  EXPECT_EQ(summary.rows[2][same], "3");
  std::filesystem::remove_all(dir);
}

// The benchmark logs' status enum (runner/ompl_log.h) is OMPL's, value for value.
TEST(OmplLog, TheStatusEnumIsOmplsOwn) {
  const auto& names = cli::ompl_status_names();
  ASSERT_EQ(names.size(), static_cast<std::size_t>(ompl::base::PlannerStatus::TYPE_COUNT));
  for (int i = 0; i < ompl::base::PlannerStatus::TYPE_COUNT; ++i)
    EXPECT_EQ(names[static_cast<std::size_t>(i)],
              ompl::base::PlannerStatus(static_cast<ompl::base::PlannerStatus::StatusType>(i)).asString());
  EXPECT_EQ(names[ompl::base::PlannerStatus::EXACT_SOLUTION], "Exact solution");
  EXPECT_EQ(names[ompl::base::PlannerStatus::TIMEOUT], "Timeout");
}

}  // namespace
}  // namespace rrtbench

namespace rrtbench {
namespace {

namespace fs = std::filesystem;

std::string slurp_file(const fs::path& p) { return testing::file_text(p.string()); }

std::string runs_without_time(const fs::path& dir) { return testing::runs_without_time(dir.string()); }

// OMPL's RRT is a planner of plans like rrt: a plan with both and a configured sampler runs
// (ompl-rrt, which draws with OMPL's own uniform sampler, only with uniform), shards, resumes and
// merges to the same outputs, and its tables have rows for both planners.
TEST(OmplPlanners, APlanWithOmplsRrtRunsShardsResumesAndMerges) {
  const fs::path root = fs::temp_directory_path() / ("rrtbench_ompl_plan_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path plan = root / "plan.json";
  std::ofstream(plan) << R"({"name": "ompl-plan", "base_seed": 3, "trials": 2, "draw": "alias",
    "planners": ["rrt", "ompl-rrt"],
    "tasks": [{"task": 2, "scenario": ")" << testing::source_path("scenarios/task2.json") << R"(", "queries": 2,
               "samplers": ["uniform", {"name": "custom-mix0.3", "sampler": "custom", "params": {"uniform_mix": 0.3}}]}]})";
  const std::string paper = " --paper " + testing::source_path("results/paper");
  auto reproduce = [&](const std::string& dir, const std::string& extra) {
    return testing::run_rrtbench("reproduce --plan " + plan.string() + paper + " --out " + (root / dir).string() + " " + extra);
  };
  const auto whole = reproduce("whole", "--jobs 2");
  ASSERT_EQ(whole.status, 0) << whole.err;
  const std::vector<cli::RunResult> rows = cli::read_runs_csv((root / "whole" / "runs.csv").string());
  std::map<std::pair<std::string, std::string>, int> cells;
  for (const cli::RunResult& r : rows) ++cells[{r.key.planner, r.key.sampler}];
  const std::map<std::pair<std::string, std::string>, int> expected = {
      {{"ompl-rrt", "uniform"}, 4}, {{"rrt", "custom-mix0.3"}, 4}, {{"rrt", "uniform"}, 4}};
  EXPECT_EQ(cells, expected);
  const std::string table = slurp_file(root / "whole" / "table.csv");
  EXPECT_NE(table.find("task2,base,ompl-rrt,uniform,4,"), std::string::npos) << table;
  EXPECT_NE(table.find("task2,base,rrt,custom-mix0.3,4,"), std::string::npos) << table;
  EXPECT_EQ(slurp_file(root / "whole" / "runs.csv").find("ompl-rrt,custom"), std::string::npos);

  // Resumed after 5 of its 12 runs: the same outputs.
  const auto first = reproduce("resumed", "--max-runs 5");
  ASSERT_EQ(first.status, 3) << first.err;
  ASSERT_EQ(reproduce("resumed", "--jobs 1").status, 0);
  EXPECT_EQ(runs_without_time(root / "resumed"), runs_without_time(root / "whole"));
  // Two shards merged by `table`: the same tables.
  ASSERT_EQ(reproduce("s1", "--shard 1/2").status, 0);
  ASSERT_EQ(reproduce("s2", "--shard 2/2").status, 0);
  const auto merged = testing::run_rrtbench("table " + (root / "s1").string() + " " + (root / "s2").string() + paper +
                                            " --out " + (root / "merged").string());
  ASSERT_EQ(merged.status, 0) << merged.err;
  for (const char* f : {"table.csv", "claims.csv", "distributions/task2.json"}) {
    EXPECT_EQ(slurp_file(root / "merged" / f), slurp_file(root / "whole" / f)) << f;
    EXPECT_EQ(slurp_file(root / "resumed" / f), slurp_file(root / "whole" / f)) << f;
  }
  EXPECT_EQ(runs_without_time(root / "merged"), runs_without_time(root / "whole"));
  // The record of one OMPL run names the planner that ran and replays from its seed.
  const cli::RunResult& ompl_row = *std::find_if(rows.begin(), rows.end(), [](const cli::RunResult& r) {
    return r.key.planner == "ompl-rrt";
  });
  const auto replay = testing::run_rrtbench("plan --scenario " + testing::source_path("scenarios/task2.json") +
                                            " --planner ompl-rrt --sampler uniform --seed " +
                                            std::to_string(ompl_row.seed) + " --start " +
                                            cli::exact_number(ompl_row.start[0]) + "," +
                                            cli::exact_number(ompl_row.start[1]) + "," +
                                            cli::exact_number(ompl_row.start[2]));
  ASSERT_EQ(replay.status, 0) << replay.err;
  const nlohmann::json record = nlohmann::json::parse(replay.out);
  EXPECT_EQ(record["planner"], "ompl-rrt");
  EXPECT_EQ(record["sampling"], "ompl");
  EXPECT_EQ(record["tree_vertices"], ompl_row.metric("tree_vertices"));
  EXPECT_EQ(record["success"], ompl_row.success());
  // An own-draw planner with another sampler is refused, naming why.
  const auto refused = testing::run_rrtbench("plan --scenario " + testing::source_path("scenarios/task2.json") +
                                             " --planner ompl-rrt --sampler goal-bias");
  EXPECT_EQ(refused.status, 2);  // a usage error, before any run
  EXPECT_NE(refused.err.find("own uniform sampler; run it with sampler uniform"), std::string::npos) << refused.err;
  // Its OMPL log names OMPL's planner, whether written by the run, its resume or the merge.
  for (const char* dir : {"whole", "resumed", "merged"}) {
    const std::string log = slurp_file(root / dir / "ompl" / "task2.log");
    EXPECT_NE(log.find("control_ompl-rrt_uniform\n3 common properties\nimplementation = ompl::control::RRT (OMPL 1.5.2)\n"),
              std::string::npos)
        << dir << "\n" << log.substr(0, 3000);
    EXPECT_NE(log.find("control_rrt_uniform\n3 common properties\nimplementation = rrtbench"), std::string::npos) << dir;
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace rrtbench
