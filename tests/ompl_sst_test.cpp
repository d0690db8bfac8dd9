// rrtbench-ompl's OMPL control::SST against rrtbench's problem (built only with OMPL).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <limits>

#include <ompl/util/Console.h>

#include "core/planning/planner_registry.h"
#include "core/run_metrics/run_metric.h"
#include "ompl_bridge/ompl_planner.h"
#include "ompl_bridge/ompl_sst_planner.h"
#include "runner/runs_csv.h"
#include "tests/shell_run.h"
#include "tests/test_support.h"

namespace rrtbench {
namespace {

using omplbridge::OmplSstOptions;
using omplbridge::OmplSstPlanner;
using testing::load_or_die;

struct Task {
  Scenario scenario;
  ScenarioSetup setup;
  Problem problem;
  explicit Task(const std::string& file) : scenario(load_or_die(file)), setup(build_setup(scenario)) {
    problem = setup.problem(scenario);
  }
  OmplSstOptions options(double pruning_radius) const {
    return {.step_s = scenario.model.step.step_s, .selection_radius = 2 * pruning_radius,
            .pruning_radius = pruning_radius};
  }
};

// The radii, delta_BN = 2 delta_s. One planner step moves tasks 1 and 3's car at most 0.0125 and
// 0.0069 in their metrics (0.0015 and 0.0011 at the slowest speed), so delta_s = 0.0015 (the
// native sst's test value) keeps witnesses about a slow step apart; task 5's bicycle moves far
// more in 0.5 s. A delta_s above the longest step keeps the tree at its root (a test below).
constexpr double kTask13PruningRadius = 0.0015;
constexpr double kTask5PruningRadius = 0.04;

class OmplSst : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

double path_cost(const Problem& p, const Tree& t, const std::vector<int>& path) {
  double c = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) c += (*p.metric)(t.state[path[i - 1]], t.state[path[i]]);
  return c;
}

/// What every run must satisfy, success or not.
void expect_sound_run(const Task& t, const OmplSstPlanner& sst, const PlanOutcome& r) {
  const Tree& tree = sst.tree();
  const Problem& p = t.problem;
  EXPECT_EQ(r.iterations, p.max_iterations);
  EXPECT_EQ(r.collision_checks, r.iterations);  // one propagation step, one validity test
  ASSERT_LE(tree.size(), p.max_iterations + 1);
  EXPECT_EQ(tree.parent[0], -1);
  EXPECT_EQ(tree.state[0], p.start);
  for (int v = 1; v < tree.size(); ++v) {
    ASSERT_LT(tree.parent[v], v);  // insertion order: the parent came first
    if (tree.removed[v]) continue;
    ASSERT_FALSE(tree.removed[tree.parent[v]]) << "live vertex " << v << " under a removed one";
    ASSERT_EQ(tree.state[v], t.setup.model->propagate(tree.state[tree.parent[v]], tree.input[v])) << v;
    ASSERT_TRUE(state_valid(p, tree.state[v])) << v;
    ASSERT_TRUE(t.scenario.space.contains(tree.sample[v])) << v;
  }
  EXPECT_EQ(metric_value(compute_run_metrics(p, tree, r), "tree_vertices"), tree.live_vertices());
  EXPECT_GE(sst.witnesses(), 1);
  EXPECT_LE(sst.witnesses(), tree.live_vertices());
  EXPECT_EQ(r.goal_distance, (*p.metric)(tree.state[r.goal_vertex], p.goal));
  if (!r.success) {
    EXPECT_TRUE(r.path.empty());
    EXPECT_EQ(r.first_solution_iteration, -1);
    for (int v = 0; v < tree.size(); ++v)
      EXPECT_FALSE(within_tolerance(t.scenario.space, tree.state[v], p.goal, p.goal_tolerance)) << v;
    return;
  }
  for (const std::vector<int>* path : {&r.path, &r.first_path}) {
    ASSERT_FALSE(path->empty());
    EXPECT_EQ(path->front(), 0);
    for (std::size_t i = 1; i < path->size(); ++i) EXPECT_EQ(tree.parent[(*path)[i]], (*path)[i - 1]);
    EXPECT_TRUE(within_tolerance(t.scenario.space, tree.state[path->back()], p.goal, p.goal_tolerance));
  }
  EXPECT_EQ(r.path.back(), r.goal_vertex);
  EXPECT_GE(r.first_solution_iteration, 1);
  EXPECT_LE(r.first_solution_iteration, r.iterations);
  const double best = path_cost(p, tree, r.path);
  EXPECT_LE(best, path_cost(p, tree, r.first_path));
  EXPECT_EQ(metric_value(compute_run_metrics(p, tree, r), "best_cost"), best);
  // The best is the least cost of all vertices within tolerance (the earliest on ties).
  for (int v = 1; v < tree.size(); ++v)
    if (within_tolerance(t.scenario.space, tree.state[v], p.goal, p.goal_tolerance)) {
      const double c = path_cost(p, tree, tree.path_to(v));
      EXPECT_TRUE(c > best || (c == best && v >= r.goal_vertex)) << v;
    }
}

TEST_F(OmplSst, GrowsSoundTreesOnTasks1And3) {
  // One random input a step rarely reaches these goals in 10,000 iterations (the native sst's
  // random_input: task 1 0 of 40 seeds); what must hold is the tree.
  for (const char* file : {"scenarios/task1.json", "scenarios/task3.json"}) {
    SCOPED_TRACE(file);
    Task t(file);
    OmplSstPlanner sst(t.problem, t.options(kTask13PruningRadius));
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE("seed " + std::to_string(seed));
      const PlanOutcome r = sst.plan(seed);
      expect_sound_run(t, sst, r);
      EXPECT_GT(sst.tree().live_vertices(), 500);
    }
  }
}

/// Runs seeds 1..n and checks each; returns {successes, runs whose best beat their first}.
std::pair<int, int> plan_seeds(const Task& t, double pruning_radius, int n) {
  OmplSstPlanner sst(t.problem, t.options(pruning_radius));
  int successes = 0, improved = 0;
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(n); ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const PlanOutcome r = sst.plan(seed);
    expect_sound_run(t, sst, r);
    successes += r.success ? 1 : 0;
    improved += r.success && r.path != r.first_path ? 1 : 0;
  }
  return {successes, improved};
}

TEST_F(OmplSst, SolvesTasks1And3FromNearerStarts) {
  // Queries a few dozen steps long, with the tasks' goals, obstacles and tolerances. Measured
  // (seeds 1-20 / 1-10): task 1 from (0.9, 0.3, 0) 19 of 20, 3 improved; task 3 from
  // (0.6, 0.8, 0), a sideways shift into the slot, 4 of 10, 1 improved.
  Task task1("scenarios/task1.json");
  task1.problem.start = {0.9, 0.3, 0.0};
  const auto [successes1, improved1] = plan_seeds(task1, kTask13PruningRadius, 8);
  EXPECT_GE(successes1, 6);
  Task task3("scenarios/task3.json");
  task3.problem.start = {0.6, 0.8, 0.0};
  const auto [successes3, improved3] = plan_seeds(task3, kTask13PruningRadius, 10);
  EXPECT_GE(successes3, 2);
  EXPECT_GE(improved1 + improved3, 1);  // the anytime part ran: some first solution was bettered
}

TEST_F(OmplSst, SolvesTask5AndImprovesItsSolutions) {
  // Measured: 20 of 20 seeds solve, all 20 improve on their first solution.
  Task t("scenarios/task5.json");
  const auto [successes, improved] = plan_seeds(t, kTask5PruningRadius, 6);
  EXPECT_GE(successes, 5);
  EXPECT_GE(improved, 3);
}

TEST_F(OmplSst, APruningRadiusAboveTheLongestStepKeepsTheRootAlone) {
  // Every child of the root lands inside the root's witness and costs more than the root, so it
  // is dropped: SST needs delta_s below the step length in the metric.
  Task t("scenarios/task3.json");
  t.problem.max_iterations = 1000;
  OmplSstPlanner sst(t.problem, t.options(0.01));
  const PlanOutcome r = sst.plan(1);
  EXPECT_EQ(r.iterations, 1000);
  EXPECT_EQ(sst.tree().size(), 1);
  EXPECT_EQ(sst.witnesses(), 1);
}

TEST_F(OmplSst, IterationsAreTheBudget) {
  Task t("scenarios/task1.json");
  for (int budget : {0, 1, 37, 500}) {
    t.problem.max_iterations = budget;
    OmplSstPlanner sst(t.problem, t.options(kTask13PruningRadius));
    const PlanOutcome r = sst.plan(3);
    EXPECT_EQ(r.iterations, budget);
    EXPECT_EQ(r.collision_checks, budget);
    EXPECT_LE(sst.tree().size(), budget + 1);
    if (budget == 0) {
      EXPECT_EQ(sst.tree().size(), 1);
    }
  }
}

// OMPL's planners honour the problem's time limit through their termination condition: a run
// whose time is up stops at the first look at the clock, and says so; a far limit changes nothing.
TEST_F(OmplSst, BothOmplPlannersStopWhenTheirTimeIsUp) {
  Task t("scenarios/task1.json");
  t.problem.max_iterations = 200'000;
  t.problem.goal_tolerance.fill(1e-12);  // a goal no run reaches: only a budget stops it
  t.problem.time_limit_s = 0.002;
  OmplSstPlanner sst(t.problem, t.options(kTask13PruningRadius));
  const PlanOutcome s = sst.plan(1);
  EXPECT_TRUE(s.timed_out);
  EXPECT_GT(s.iterations, 0);
  EXPECT_LT(s.iterations, 200'000);
  omplbridge::OmplPlanner rrt(t.problem, {.step_s = t.scenario.model.step.step_s});
  const PlanOutcome r = rrt.plan(1, 0.0);
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.success);
  EXPECT_LT(r.iterations, 200'000);
  EXPECT_EQ(r.iterations % Deadline::kIterationsPerCheck, 0);

  Task far("scenarios/task1.json");
  far.problem.time_limit_s = 1e6;
  omplbridge::OmplPlanner limited(far.problem, {.step_s = far.scenario.model.step.step_s});
  const Task none("scenarios/task1.json");
  omplbridge::OmplPlanner unlimited(none.problem, {.step_s = none.scenario.model.step.step_s});
  const PlanOutcome a = limited.plan(3, 0.05), b = unlimited.plan(3, 0.05);
  EXPECT_FALSE(a.timed_out);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.success, b.success);
}

TEST_F(OmplSst, StartAtTheGoalSucceedsWithoutIterating) {
  Task t("scenarios/task1.json");
  t.problem.start = t.problem.goal;
  OmplSstPlanner sst(t.problem, t.options(kTask13PruningRadius));
  const PlanOutcome r = sst.plan(1);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.collision_checks, 0);
  EXPECT_EQ(r.path, std::vector<int>{0});
  EXPECT_EQ(r.first_path, std::vector<int>{0});
  EXPECT_EQ(r.first_solution_iteration, 0);
  EXPECT_EQ(r.goal_distance, 0.0);
  EXPECT_EQ(sst.tree().size(), 1);
}

TEST_F(OmplSst, RunsReplayAloneWhateverRanBefore) {
  Task t("scenarios/task3.json");
  t.problem.max_iterations = 3000;
  OmplSstPlanner busy(t.problem, t.options(kTask13PruningRadius));
  (void)busy.plan(7);
  // Other OMPL planners and RNGs in between advance OMPL's process-wide seed sequence.
  omplbridge::OmplPlanner rrt(t.problem, {.step_s = t.scenario.model.step.step_s});
  (void)rrt.plan(5, 0.05);
  const PlanOutcome after = busy.plan(8);
  const std::uint64_t after_tree = testing::tree_hash(busy.tree());
  OmplSstPlanner fresh(t.problem, t.options(kTask13PruningRadius));
  testing::expect_same_run(fresh.plan(8), after);
  EXPECT_EQ(testing::tree_hash(fresh.tree()), after_tree);
  EXPECT_EQ(fresh.witnesses(), busy.witnesses());
  (void)fresh.plan(9);
  EXPECT_NE(testing::tree_hash(fresh.tree()), after_tree);  // the seed matters
}

TEST_F(OmplSst, Ompl152KeepsTheVerticesItBeat) {
  // OMPL 1.5.2's SST never deactivates nor removes a beaten representative (its pruning loop
  // tests inactive_ before setting it): the tree is every vertex added, and more of them than
  // witnesses, so some were beaten and stayed.
  Task t("scenarios/task1.json");
  t.problem.max_iterations = 4000;
  OmplSstPlanner sst(t.problem, t.options(kTask13PruningRadius));
  for (std::uint64_t seed : {1, 2}) {
    (void)sst.plan(seed);
    EXPECT_EQ(sst.tree().removed_count, 0);
    EXPECT_LT(sst.witnesses(), sst.tree().live_vertices());
  }
}

TEST_F(OmplSst, RejectsBadOptionsAndStarts) {
  Task t("scenarios/task1.json");
  for (const OmplSstOptions& o : {OmplSstOptions{.step_s = 0.4, .selection_radius = 0.0, .pruning_radius = 0.01},
                                  OmplSstOptions{.step_s = 0.4, .selection_radius = 0.02, .pruning_radius = -1.0},
                                  OmplSstOptions{.step_s = 0.4, .selection_radius = std::numeric_limits<double>::infinity(),
                                                 .pruning_radius = 0.01},
                                  OmplSstOptions{.step_s = 0.4, .selection_radius = std::nan(""), .pruning_radius = 0.01},
                                  OmplSstOptions{.step_s = 0.0, .selection_radius = 0.02, .pruning_radius = 0.01}})
    EXPECT_THROW(OmplSstPlanner(t.problem, o), std::invalid_argument);
  t.problem.start = {0.7, 0.3, 0.0};  // inside the blocking box
  OmplSstPlanner sst(t.problem, t.options(kTask13PruningRadius));
  EXPECT_THROW((void)sst.plan(1), std::invalid_argument);
}

TEST(OmplSstSection, ReadsTheNativeSection) {
  const auto s = omplbridge::read_sst_section(Json::parse(R"({"selection_radius": 0.03, "pruning_radius": 0.015})"), 0.4);
  EXPECT_EQ(s.options.step_s, 0.4);
  EXPECT_EQ(s.options.selection_radius, 0.03);
  EXPECT_EQ(s.options.pruning_radius, 0.015);
  EXPECT_EQ(s.extension, "select_input");
  EXPECT_EQ(omplbridge::read_sst_section(
                Json::parse(R"({"selection_radius": 1, "pruning_radius": 2, "extension": "random_input"})"), 0.1)
                .extension,
            "random_input");
  for (const char* bad : {R"([])", R"({"pruning_radius": 0.01})", R"({"selection_radius": 0.02})",
                          R"({"selection_radius": "0.02", "pruning_radius": 0.01})",
                          R"({"selection_radius": 0, "pruning_radius": 0.01})",
                          R"({"selection_radius": 0.02, "pruning_radius": -0.01})",
                          R"({"selection_radius": 0.02, "pruning_radius": 0.01, "extension": "rrt"})",
                          R"({"selection_radius": 0.02, "pruning_radius": 0.01, "extension": 1})",
                          R"({"selection_radius": 0.02, "pruning_radius": 0.01, "goal_bias": 0.1})"}) {
    EXPECT_THROW(omplbridge::read_sst_section(Json::parse(bad), 0.4), std::invalid_argument) << bad;
  }
  const Json inf = {{"selection_radius", std::numeric_limits<double>::infinity()}, {"pruning_radius", 0.01}};
  EXPECT_THROW(omplbridge::read_sst_section(inf, 0.4), std::invalid_argument);
}

// The executable: `--planner sst` and `--planners sst` look "sst" up in the planner registry and
// read /planner/sst.
using testing::run_shell;
const std::string kOmplExe = RRTBENCH_OMPL_EXE;

/// Task 1 with /planner/sst (random_input, the radii above) and a start 15 cm before the goal.
std::filesystem::path task1_with_sst(const std::filesystem::path& dir) {
  std::ifstream in(testing::source_path("scenarios/task1.json"));
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(in);
  j["planner"]["sst"] = {{"selection_radius", 2 * kTask13PruningRadius},
                         {"pruning_radius", kTask13PruningRadius},
                         {"extension", "random_input"}};
  j["query"]["start"] = {{"x_m", 0.9}, {"y_m", 0.3}, {"theta_rad", 0.0}};
  std::filesystem::create_directories(dir);
  const auto file = dir / "task1_sst.json";
  std::ofstream(file) << j.dump(2) << "\n";
  return file;
}

TEST(OmplSstCli, UsageErrorsComeBeforeTheScenarioLoads) {
  const std::string task1 = testing::source_path("scenarios/task1.json");
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {
           Case{"plan --scenario " + task1 + " --planner sst --sampler uniform --sampling rrtbench",
                "--sampling rrtbench is for rrt"},
           Case{"plan --scenario " + task1 + " --planner sst --sampler goal-bias", "goal bias 0"},
           Case{"plan --scenario " + task1 + " --planner sst --sampler uniform --success-rule msl_nearest_vertex",
                "--success-rule is rrt's"},
           Case{"compare " + task1 + " --planners rrt,prm --out /tmp/x", "(known: rrt, sst)"},
       }) {
    const auto r = run_shell(kOmplExe + " " + c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
}

TEST(OmplSstCli, PlanRunsOmplsSstFromTheSection) {
  const auto dir = std::filesystem::temp_directory_path() / "rrtbench_ompl_sst_plan";
  const std::string args = "plan --scenario " + task1_with_sst(dir).string() +
                           " --planner sst --sampler uniform --seed 3 --max-iterations 2000 --tree-out " +
                           (dir / "tree.csv").string();
  const auto a = run_shell(kOmplExe + " " + args);
  const auto b = run_shell(kOmplExe + " " + args);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const nlohmann::json j = testing::record_without_time(a.out);
  EXPECT_EQ(j, testing::record_without_time(b.out));  // a run replays alone
  EXPECT_EQ(j["planner"], "ompl-sst");  // the registered planner that ran
  EXPECT_EQ(j["implementation"], "ompl::control::SST (OMPL 1.5.2)");
  EXPECT_EQ(j["sampling"], "ompl");
  EXPECT_EQ(j["success_rule"], kAnyVertexRule);
  EXPECT_EQ(j["iterations"], 2000);
  EXPECT_TRUE(std::filesystem::exists(dir / "tree.csv"));
  std::filesystem::remove_all(dir);
}

TEST(OmplSstCli, CompareRunsTheNativeSstBesideOmpls) {
  const auto dir = std::filesystem::temp_directory_path() / "rrtbench_ompl_sst_compare";
  std::filesystem::remove_all(dir);
  const auto scenario = task1_with_sst(dir / "in");
  const auto r = run_shell(kOmplExe + " compare " + scenario.string() +
                           " --planners rrt,sst --trials 2 --max-iterations 400 --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<cli::RunResult> runs = cli::read_runs_csv((dir / "out" / "runs.csv").string());
  ASSERT_EQ(runs.size(), 10u);  // rrt's three contenders and sst's two, two trials each
  EXPECT_EQ(runs[6].key.planner, "sst");
  EXPECT_EQ(runs[8].key.planner, "ompl-sst");
  EXPECT_EQ(runs[6].seed, runs[8].seed);  // the same seed, OMPL's own draws
  EXPECT_EQ(metric_value(runs[8].metrics, "iterations"), 400);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rrtbench
