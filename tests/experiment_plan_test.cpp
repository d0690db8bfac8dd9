// Plan variants (runner/experiment_plan.h): overrides by JSON pointer, grid sweeps, layouts from
// another scenario file; names, seeds and validation, all before any run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "runner/experiment.h"
#include "runner/experiment_plan.h"

namespace {

namespace fs = std::filesystem;
using namespace rrtbench;
using namespace rrtbench::cli;

const std::string kSource = RRTBENCH_SOURCE_DIR;
// Plans below are "in" scenarios/experiments/, so "../task2.json" resolves as in paper.json.
const std::string kPlanPath = kSource + "/scenarios/experiments/test_plan.json";

std::string plan_with_variants(const std::string& variants) {
  return R"({"name": "t", "base_seed": 7, "trials": 2, "draw": "alias", "tasks": [{"task": 2, "scenario": "../task2.json", "queries": 3,
             "samplers": ["uniform", "custom"])" +
         (variants.empty() ? std::string() : ", \"variants\": " + variants) + "}]}";
}

ExperimentPlan load(const std::string& variants) { return load_experiment_plan_text(plan_with_variants(variants), kPlanPath); }

// The error a plan fails with ("" when it loads).
std::string error_of(const std::string& variants) {
  try {
    load(variants);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

std::map<RunKey, std::uint64_t> seeds(const ExperimentPlan& plan) {
  std::map<RunKey, std::uint64_t> out;
  for (const PlannedRun& r : expand_plan(plan)) out[r.key] = r.seed;
  return out;
}

TEST(PlanVariants, OverridesSweepsAndLayoutsMakeNamedScenarios) {
  const ExperimentPlan plan = load(R"([
      {"name": "dt-0.3", "overrides": {"/planner/step_s": 0.3, "/planner/goal_tolerance/x_m": 0.07}},
      {"sweep": {"/planner/goal_bias": [0.1, 0.3], "/planner/step_s": [0.25, 0.5]}, "labels": {"/planner/goal_bias": "p"}},
      {"name": "task3-room", "scenario": "../task3.json"},
      {"sweep": {"/planner/goal_bias": [0.2]}, "factor": "goal bias"},
      {"name": "tight", "overrides": {"/planner/goal_tolerance/x_m": 0.02}, "factor": "tolerance", "level": 0.02}])");
  const PlanTask& t = plan.tasks.at(0);
  std::vector<std::string> names;
  for (const PlanVariant& v : t.variants) names.push_back(v.name);
  EXPECT_EQ(names, (std::vector<std::string>{"base", "dt-0.3", "p-0.1--step_s-0.25", "p-0.1--step_s-0.5",
                                             "p-0.3--step_s-0.25", "p-0.3--step_s-0.5", "task3-room", "goal_bias-0.2",
                                             "tight"}));
  // What each varies, for studies: given, a one-pointer sweep's label and value, or the name.
  EXPECT_EQ(t.variants[0].factor, "");
  EXPECT_EQ(t.variants[1].factor, "dt-0.3");
  EXPECT_EQ(t.variants[1].level, "dt-0.3");
  EXPECT_EQ(t.variants[2].factor, "p-0.1--step_s-0.25");
  EXPECT_EQ(t.variants[7].factor, "goal bias");
  EXPECT_EQ(t.variants[7].level, 0.2);
  EXPECT_EQ(t.variants[8].factor, "tolerance");
  EXPECT_EQ(t.variants[8].level, 0.02);
  const Scenario& base = t.base().scenario;
  EXPECT_EQ(base.model.step.step_s, 0.25);  // task2.json as written
  EXPECT_TRUE(t.base().text.empty());
  const Scenario& dt = t.variants[1].scenario;
  EXPECT_EQ(dt.model.step.step_s, 0.3);
  EXPECT_EQ(dt.planner.goal_tolerance[0], 0.07);
  EXPECT_EQ(dt.planner.goal_tolerance[1], base.planner.goal_tolerance[1]);  // only what was overridden
  EXPECT_EQ(dt.planner.goal_bias, base.planner.goal_bias);
  const Scenario& grid = t.variants[4].scenario;  // p-0.3--step_s-0.25
  EXPECT_EQ(grid.planner.goal_bias, 0.3);
  EXPECT_EQ(grid.model.step.step_s, 0.25);
  // A layout: another file's world, under the task's name so its runs group with the task's.
  const Scenario& room = t.variants[6].scenario;
  EXPECT_EQ(room.name, "task2");
  EXPECT_NE(room.obstacles.size() == base.obstacles.size() && room.goal == base.goal, true);
  // Every variant is a scenario of its own (its hash is its text's), every one named task2.
  std::set<std::uint64_t> hashes;
  for (const PlanVariant& v : t.variants) {
    EXPECT_EQ(v.scenario.name, "task2") << v.name;
    hashes.insert(v.scenario.content_hash);
  }
  EXPECT_EQ(hashes.size(), t.variants.size());
  EXPECT_EQ(expand_plan(plan).size(), 9u * 2 * 3 * 2);
  EXPECT_EQ(run_count(plan), 9.0L * 2 * 3 * 2);
}

// A variant may run a subset of the task's samplers (a layout where Algorithm 1 finds no path
// cannot feed the learned ones); it then needs no collection.
TEST(PlanVariants, AVariantMayRunSomeOfTheTasksSamplers) {
  const ExperimentPlan plan = load(R"([{"name": "a", "overrides": {"/planner/step_s": 0.3}, "samplers": ["uniform"]}])");
  const PlanTask& t = plan.tasks.at(0);
  EXPECT_EQ(names(t.variants[0].samplers), (std::vector<std::string>{"uniform", "custom"}));
  EXPECT_EQ(names(t.variants[1].samplers), (std::vector<std::string>{"uniform"}));
  const auto runs = expand_plan(plan);
  EXPECT_EQ(runs.size(), (2u + 1u) * 3 * 2);
  EXPECT_EQ(run_count(plan), 3.0L * 3 * 2);
  for (const PlannedRun& r : runs)
    if (r.key.variant == "a") {
      EXPECT_EQ(r.key.sampler, "uniform");
      EXPECT_EQ(t.samplers[static_cast<std::size_t>(r.sampler)].name, "uniform");  // indices stay the task's
    }
  EXPECT_EQ(run_config_json(plan, 1, 1)["tasks"][0]["variants"][0]["samplers"], OrderedJson::array({"uniform"}));
  EXPECT_NE(error_of(R"([{"name": "a", "overrides": {"/planner/step_s": 0.3}, "samplers": ["goal-bias"]}])")
                .find("/tasks/0/variants/0/samplers: sampler goal-bias is not one of the task's"),
            std::string::npos);
  EXPECT_NE(error_of(R"([{"name": "a", "overrides": {"/planner/step_s": 0.3}, "samplers": []}])")
                .find("/tasks/0/variants/0/samplers: expected a non-empty array"),
            std::string::npos);
}

TEST(PlanTasks, ATaskMayHaveTrialsOfItsOwn) {
  std::string text = plan_with_variants("");
  text.replace(text.find(R"("queries": 3)"), 12, R"("queries": 3, "trials": 5)");
  const ExperimentPlan plan = load_experiment_plan_text(text, kPlanPath);
  EXPECT_EQ(plan.trials_of(plan.tasks.at(0)), 5);
  EXPECT_EQ(expand_plan(plan).size(), 2u * 3 * 5);
  EXPECT_EQ(run_count(plan), 2.0L * 3 * 5);
  EXPECT_EQ(run_config_json(plan, 1, 1)["tasks"][0]["trials"], 5);
  // The first trials are the plan-wide ones: the same runs, the same seeds.
  std::map<RunKey, std::uint64_t> own = seeds(plan), plain = seeds(load(""));
  for (const auto& [key, seed] : plain) EXPECT_EQ(own.at(key), seed) << key.text();
  EXPECT_FALSE(run_config_json(load(""), 1, 1)["tasks"][0].contains("trials"));
}

TEST(PlanVariants, AddingAVariantChangesNoOtherRunsSeed) {
  const auto none = seeds(load(""));
  const auto one = seeds(load(R"([{"name": "a", "overrides": {"/planner/step_s": 0.3}}])"));
  const auto two = seeds(load(R"([{"name": "b", "overrides": {"/planner/step_s": 0.5}}, {"name": "a", "overrides": {"/planner/step_s": 0.3}}])"));
  ASSERT_EQ(one.size(), 2 * none.size());
  ASSERT_EQ(two.size(), 3 * none.size());
  for (const auto& [key, seed] : one) EXPECT_EQ(two.at(key), seed) << key.text();
  for (const auto& [key, seed] : none) EXPECT_EQ(one.at(key), seed) << key.text();
  // A variant's runs have seeds of their own: none repeats a base run's or another variant's.
  std::set<std::uint64_t> distinct;
  for (const auto& [key, seed] : two) distinct.insert(seed);
  EXPECT_EQ(distinct.size(), two.size());
}

TEST(PlanVariants, AVariantIsPartOfTheRunConfiguration) {
  const OrderedJson without = run_config_json(load(""), 1, 1);
  EXPECT_FALSE(without["tasks"][0].contains("variants"));  // a plan without variants keeps its configuration
  const OrderedJson a = run_config_json(load(R"([{"name": "a", "overrides": {"/planner/step_s": 0.3}}])"), 1, 1);
  const OrderedJson b = run_config_json(load(R"([{"name": "a", "overrides": {"/planner/step_s": 0.5}}])"), 1, 1);
  ASSERT_TRUE(a["tasks"][0].contains("variants"));
  EXPECT_EQ(a["tasks"][0]["variants"][0]["name"], "a");
  EXPECT_EQ(a["tasks"][0]["variants"][0]["overrides"]["/planner/step_s"], 0.3);
  EXPECT_NE(run_config_difference(Json::parse(a.dump()), Json::parse(b.dump())), "");
}

TEST(PlanVariants, BadVariantsAreRefusedNamingThePlaceInThePlan) {
  struct Case {
    std::string variants, message;
  };
  for (const Case& c : {
           Case{R"({"name": "a"})", "/tasks/0/variants: expected an array of variants"},
           Case{R"([{"name": "a"}])", "/tasks/0/variants/0: a variant needs \"overrides\", a \"scenario\" of its own, or both"},
           Case{R"([{"name": "a b", "overrides": {"/planner/step_s": 0.3}}])", "variant name \"a b\" may hold only letters"},
           Case{R"([{"name": "base", "overrides": {"/planner/step_s": 0.3}}])", "variant name \"base\" is the task's scenario as written"},
           // distributions/task2.json is the base's file: a directory of that name would take its place.
           Case{R"([{"name": "task2.json", "overrides": {"/planner/step_s": 0.3}}])", "variant name \"task2.json\" ends in .json"},
           Case{R"([{"name": "a", "overrides": {"/planner/step_s": 0.3}}, {"name": "a", "overrides": {"/planner/step_s": 0.5}}])",
                "/tasks/0/variants/1: variant a is also made at /tasks/0/variants/0"},
           Case{R"([{"name": "a", "overrides": {"/planner/stepsize": 0.3}}])", "unknown key"},
           Case{R"([{"name": "a", "overrides": {"/plannr/step_s": 0.3}}])",
                "/tasks/0/variants/0/overrides/~1plannr~1step_s: no field /plannr/step_s in"},
           Case{R"([{"name": "a", "overrides": {"planner/step_s": 0.3}}])", "is not a JSON pointer to a field"},
           Case{R"([{"name": "a", "overrides": {"": 0.3}}])", "an override must name a field, not the whole scenario"},
           Case{R"([{"name": "a", "overrides": {"/name": "task9"}}])", "a variant keeps its task's name"},
           Case{R"([{"name": "a", "overrides": {"/planner/step_s": -0.3}}])", "/tasks/0/variants/0 (variant a): does not load: "},
           Case{R"([{"name": "a", "overrides": {"/planner/step_s": "fast"}}])", "(variant a): does not load: "},
           Case{R"([{"name": "a", "scenario": "../no_such_task.json"}])", "(variant a): scenario does not load: "},
           Case{R"([{"sweep": {}}])", "/tasks/0/variants/0/sweep: expected an object of pointer -> non-empty array"},
           Case{R"([{"sweep": {"/planner/step_s": []}}])", "/tasks/0/variants/0/sweep/~1planner~1step_s: expected a non-empty array"},
           Case{R"([{"sweep": {"/planner/goal_tolerance": [{"x_m": 0.1}]}}])", "a sweep's values are numbers, strings or booleans"},
           Case{R"([{"sweep": {"/planner/step_s": [0.3]}, "labels": {"/planner/goal_bias": "p"}}])",
                "a label for a pointer the sweep does not have"},
           Case{R"([{"sweep": {"/planner/step_s": [0.3]}, "name": "x"}])", "a sweep's variants are named from its values"},
           Case{R"([{"sweep": {"/planner/step_s": [1e+30]}}])", "variant name \"step_s-1e+30\" may hold only letters"},
           Case{R"([{"sweep": {"/planner/step_s": [0.3, 0.3]}}])", "variant step_s-0.3 is also made at"},
       }) {
    const std::string e = error_of(c.variants);
    EXPECT_NE(e.find(c.message), std::string::npos) << c.variants << "\n  gave: " << e;
    EXPECT_NE(e.find(kPlanPath), std::string::npos) << e;  // the plan file is named
  }
  // A sweep's grid is bounded: 40 x 40 > 1000 variants.
  std::string values;
  for (int i = 1; i <= 40; ++i) values += (i > 1 ? ", " : "") + std::to_string(i);
  const std::string e = error_of(R"([{"sweep": {"/planner/max_iterations": [)" + values + R"(], "/planner/substeps": [)" +
                                 values + "]}}]");
  EXPECT_NE(e.find("/tasks/0/variants/0/sweep: the task's variants, this sweep's included, are more than 1000"),
            std::string::npos) << e;
  // The limit is the task's, checked before a sweep is expanded: two sweeps of 600.
  std::string v600;
  for (int i = 1; i <= 600; ++i) v600 += (i > 1 ? ", " : "") + std::to_string(i);
  const std::string two = error_of(R"([{"sweep": {"/planner/max_iterations": [)" + v600 + R"(]}}, {"sweep": {"/planner/substeps": [)" +
                                   v600 + "]}}]");
  EXPECT_NE(two.find("/tasks/0/variants/1/sweep: the task's variants, this sweep's included, are more than 1000"),
            std::string::npos) << two.substr(0, 300);
  // A sweep's bad pointer is named where the plan writes it, once for all its cells.
  const std::string bad = error_of(R"([{"sweep": {"/plannr/step_s": [0.3, 0.4, 0.5]}}])");
  const std::string at = "/tasks/0/variants/0/sweep/~1plannr~1step_s: no field /plannr/step_s";
  ASSERT_NE(bad.find(at), std::string::npos) << bad;
  EXPECT_EQ(bad.find(at, bad.find(at) + 1), std::string::npos) << bad;
}

}  // namespace
