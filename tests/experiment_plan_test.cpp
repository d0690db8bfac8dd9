// Plan variants (runner/experiment_plan.h): overrides by JSON pointer, grid sweeps, layouts from
// another scenario file; configured and swept samplers and planners; names, seeds and
// validation, all before any run; the committed plans' run configurations.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "core/planning/sst.h"
#include "core/text_file.h"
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

// ---- Configured samplers and planners (ComponentConfig) ----

// A plan of one task with these samplers and planners (JSON; planners "" for the default).
std::string plan_of(const std::string& samplers, const std::string& planners = "", const std::string& draw = "alias",
                    const std::string& scenario = "../task2.json", const std::string& variants = "") {
  return R"({"name": "t", "base_seed": 7, "trials": 2, "draw": ")" + draw + "\"" +
         (planners.empty() ? std::string() : ", \"planners\": " + planners) + R"(, "tasks": [{"task": 2, "scenario": ")" +
         scenario + R"(", "queries": 3, "samplers": )" + samplers +
         (variants.empty() ? std::string() : ", \"variants\": " + variants) + "}]}";
}

ExperimentPlan load_plan(const std::string& text) { return load_experiment_plan_text(text, kPlanPath); }

std::string error_of_plan(const std::string& text) {
  try {
    load_plan(text);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(PlanComponents, AConfiguredSamplerHasItsParamsResolvedAndThePlansDrawAsDefault) {
  const ExperimentPlan plan = load_plan(plan_of(R"(["uniform", "custom",
      {"name": "custom-mix0.3", "sampler": "custom", "params": {"uniform_mix": 0.3}},
      {"name": "joint-alias", "sampler": "custom-joint", "params": {"draw": "alias"}},
      {"sampler": "halton", "params": {"uniform_mix": 0.5}}])",
                                                "", "rejection"));
  const auto& s = plan.tasks.at(0).samplers;
  ASSERT_EQ(names(s), (std::vector<std::string>{"uniform", "custom", "custom-mix0.3", "joint-alias", "halton"}));
  EXPECT_EQ(s[0].component, "uniform");
  EXPECT_EQ(s[0].params, Json::object());
  // Every declared parameter, the plan's draw where the entry does not set it.
  EXPECT_EQ(s[1].params, Json::parse(R"({"draw": "rejection", "uniform_mix": 0.0})"));
  EXPECT_EQ(s[2].component, "custom");
  EXPECT_EQ(s[2].params, Json::parse(R"({"draw": "rejection", "uniform_mix": 0.3})"));
  EXPECT_EQ(s[3].params, Json::parse(R"({"draw": "alias", "uniform_mix": 0.0})"));
  EXPECT_EQ(s[4].params, Json::parse(R"({"uniform_mix": 0.5})"));  // halton draws no bins
  // Runs are keyed, and seeded, by the config's name.
  std::set<std::string> keyed;
  for (const PlannedRun& r : expand_plan(plan)) {
    keyed.insert(r.key.sampler);
    EXPECT_EQ(r.key.sampler, s[static_cast<std::size_t>(r.sampler)].name);
    EXPECT_EQ(r.seed, run_seed(7, r.key.identity()));
  }
  EXPECT_EQ(keyed, (std::set<std::string>{"uniform", "custom", "custom-mix0.3", "joint-alias", "halton"}));
  // run_config.json: names where the name alone says it all (draw is the plan's field), else
  // the entry whole.
  const OrderedJson config = run_config_json(plan, 1, 1)["tasks"][0]["samplers"];
  EXPECT_EQ(config[0], "uniform");
  EXPECT_EQ(config[1], "custom");
  EXPECT_EQ(config[2].dump(), R"({"name":"custom-mix0.3","sampler":"custom","params":{"draw":"rejection","uniform_mix":0.3}})");
  EXPECT_EQ(config[4].dump(), R"({"name":"halton","sampler":"halton","params":{"uniform_mix":0.5}})");
  // An entry that sets what the name alone would is that name.
  const ExperimentPlan same = load_plan(plan_of(R"([{"sampler": "custom", "params": {"uniform_mix": 0, "draw": "alias"}}])"));
  EXPECT_EQ(run_config_json(same, 1, 1)["tasks"][0]["samplers"], OrderedJson::array({"custom"}));
}

TEST(PlanComponents, PlainNamedRunsKeepTheirSeedsAndAConfiguredSamplersDeriveFromItsName) {
  const auto plain = seeds(load_plan(plan_of(R"(["uniform", "custom"])")));
  const auto more = seeds(load_plan(plan_of(R"(["uniform", "custom", {"name": "m", "sampler": "custom", "params": {"uniform_mix": 0.3}}])")));
  const auto renamed = seeds(load_plan(plan_of(R"(["uniform", "custom", {"name": "n", "sampler": "custom", "params": {"uniform_mix": 0.3}}])")));
  ASSERT_EQ(more.size(), plain.size() * 3 / 2);
  for (const auto& [key, seed] : plain) {
    EXPECT_EQ(more.at(key), seed) << key.text();
    // As before configs: the seed of the registry name's identity.
    EXPECT_EQ(seed, run_seed(7, RunIdentity{"task2", "base", "rrt", key.sampler, static_cast<std::uint64_t>(key.query),
                                            static_cast<std::uint64_t>(key.trial)}));
  }
  for (const auto& [key, seed] : more) {
    if (key.sampler != "m") continue;
    RunKey as_custom = key, as_n = key;
    as_custom.sampler = "custom";
    as_n.sampler = "n";
    EXPECT_NE(seed, more.at(as_custom)) << key.text();  // not the plain sampler's runs again
    EXPECT_NE(seed, renamed.at(as_n)) << key.text();    // another name, other seeds
  }
}

TEST(PlanComponents, SweepsExpandInOrderNamedByTheirValues) {
  const ExperimentPlan plan = load_plan(plan_of(R"(["uniform",
      {"sampler": "custom", "sweep": {"uniform_mix": [0, 0.1, 0.3]}},
      {"sampler": "custom-joint", "sweep": {"uniform_mix": [0, 0.5], "draw": ["alias", "rejection"]}, "labels": {"uniform_mix": "mix"}}])"));
  const auto& s = plan.tasks.at(0).samplers;
  EXPECT_EQ(names(s), (std::vector<std::string>{"uniform", "custom-uniform_mix-0", "custom-uniform_mix-0.1",
                                                "custom-uniform_mix-0.3", "custom-joint-draw-alias--mix-0",
                                                "custom-joint-draw-alias--mix-0.5", "custom-joint-draw-rejection--mix-0",
                                                "custom-joint-draw-rejection--mix-0.5"}));
  EXPECT_EQ(s[1].params, Json::parse(R"({"draw": "alias", "uniform_mix": 0})"));  // the default value is an entry too
  EXPECT_EQ(s[2].params.at("uniform_mix"), 0.1);
  EXPECT_EQ(s[7].component, "custom-joint");
  EXPECT_EQ(s[7].params, Json::parse(R"({"draw": "rejection", "uniform_mix": 0.5})"));
  EXPECT_EQ(expand_plan(plan).size(), 8u * 3 * 2);
  // A variant may run some of them, by name or as the task configures them.
  const ExperimentPlan some = load_plan(plan_of(R"(["uniform", {"sampler": "custom", "sweep": {"uniform_mix": [0.1, 0.3]}}])", "",
                                                "alias", "../task2.json",
                                                R"([{"name": "a", "overrides": {"/planner/step_s": 0.3}, "samplers": ["custom-uniform_mix-0.3"]},
                                                    {"name": "b", "overrides": {"/planner/step_s": 0.5}, "samplers": [{"sampler": "custom", "sweep": {"uniform_mix": [0.1]}}]}])"));
  EXPECT_EQ(names(some.tasks.at(0).variants.at(1).samplers), (std::vector<std::string>{"custom-uniform_mix-0.3"}));
  EXPECT_EQ(names(some.tasks.at(0).variants.at(2).samplers), (std::vector<std::string>{"custom-uniform_mix-0.1"}));
  EXPECT_EQ(run_config_json(some, 1, 1)["tasks"][0]["variants"][0]["samplers"], OrderedJson::array({"custom-uniform_mix-0.3"}));
  // Planners sweep the same way.
  const ExperimentPlan planners = load_plan(plan_of(R"(["uniform"])", R"(["rrt", {"planner": "sst", "sweep": {"pruning_radius": [0.001, 0.003]}}])"));
  EXPECT_EQ(names(planners.planners), (std::vector<std::string>{"rrt", "sst-pruning_radius-0.001", "sst-pruning_radius-0.003"}));
  EXPECT_EQ(planners.planners[2].params, Json::parse(R"({"pruning_radius": 0.003})"));
}

TEST(PlanComponents, PlannerParamsOverlayEachScenariosSectionAndAreChecked) {
  const ExperimentPlan plan = load_plan(plan_of(R"(["uniform"])",
                                                R"(["rrt", "sst", {"name": "sst-wide", "planner": "sst", "params": {"selection_radius": 0.01}}])",
                                                "alias", "../task2.json", R"([{"name": "a", "overrides": {"/planner/sst/pruning_radius": 0.005}}])"));
  ASSERT_EQ(names(plan.planners), (std::vector<std::string>{"rrt", "sst", "sst-wide"}));
  const ComponentConfig& wide = plan.planners[2];
  EXPECT_EQ(wide.component, "sst");
  EXPECT_EQ(wide.params, Json::parse(R"({"selection_radius": 0.01})"));
  const PlanTask& t = plan.tasks.at(0);
  const std::optional<Json> base = planner_section(wide, t.variants[0].scenario);
  ASSERT_TRUE(base.has_value());
  EXPECT_EQ(*base, Json::parse(R"({"selection_radius": 0.01, "pruning_radius": 0.002, "extension": "select_input"})"));
  EXPECT_EQ(planner_section(wide, t.variants[1].scenario)->at("pruning_radius"), 0.005);  // the variant's own
  EXPECT_EQ(planner_section(plan.planners[1], t.variants[0].scenario), t.variants[0].scenario.planner.sections.at("sst"));
  EXPECT_FALSE(planner_section(plan.planners[0], t.variants[0].scenario).has_value());  // rrt has no section
  // What the engine builds SST from: the plan's radius.
  Diagnostics problems;
  const std::optional<SstParams> params = read_sst_params(JsonContext("t", problems), *base, "");
  ASSERT_TRUE(params.has_value());
  EXPECT_EQ(params->selection_radius, 0.01);
  EXPECT_EQ(params->pruning_radius, 0.002);
  std::set<std::string> keyed;
  for (const PlannedRun& r : expand_plan(plan)) keyed.insert(r.key.planner);
  EXPECT_EQ(keyed, (std::set<std::string>{"rrt", "sst", "sst-wide"}));
  const OrderedJson config = run_config_json(plan, 1, 1)["planners"];
  EXPECT_EQ(config.dump(), R"(["rrt","sst",{"name":"sst-wide","planner":"sst","params":{"selection_radius":0.01}}])");
}

TEST(PlanComponents, BadEntriesAreRefusedAtTheirPlaceInThePlan) {
  struct Case {
    std::string samplers, planners, message;
  };
  const std::string u = R"(["uniform"])";
  for (const Case& c : {
           Case{R"(["uniform", "gaussian"])", "", "/tasks/0/samplers/1: unknown sampler \"gaussian\" (known: custom,"},
           Case{R"([{"name": "g", "sampler": "gaussian"}])", "", "/tasks/0/samplers/0/sampler: unknown sampler \"gaussian\""},
           Case{R"([{"name": "g"}])", "", "/tasks/0/samplers/0: missing key \"sampler\""},
           Case{R"([3])", "", "/tasks/0/samplers/0: expected a sampler name, {\"name\", \"sampler\", \"params\"} or"},
           Case{R"([{"name": "c", "sampler": "custom", "param": {}}])", "", "/tasks/0/samplers/0/param: unknown key \"param\""},
           Case{R"([{"name": "c", "sampler": "custom", "params": {"mix": 0.3}}])", "",
                "/tasks/0/samplers/0/params/mix: sampler custom takes no parameter mix"},
           Case{R"([{"name": "c", "sampler": "custom", "params": {"uniform_mix": "lots"}}])", "",
                "/tasks/0/samplers/0/params/uniform_mix: sampler custom: uniform_mix must be a number, found a string"},
           Case{R"([{"name": "c", "sampler": "custom", "params": {"uniform_mix": 1.5}}])", "",
                "/tasks/0/samplers/0/params/uniform_mix: sampler custom: uniform_mix: 1.500000 is outside [0, 1]"},
           Case{R"([{"name": "c", "sampler": "custom", "params": {"draw": "fast"}}])", "",
                "/tasks/0/samplers/0/params/draw: sampler custom: draw: \"fast\" is not alias or rejection"},
           Case{R"([{"name": "c", "sampler": "custom", "params": [0.3]}])", "",
                "/tasks/0/samplers/0/params: expected an object of parameter -> value"},
           // A plain "uniform" elsewhere (a table, a claim) would be these runs.
           Case{R"([{"name": "uniform", "sampler": "custom"}])", "",
                "/tasks/0/samplers/0: sampler name \"uniform\" is the registry's sampler uniform"},
           Case{R"([{"name": "collect", "sampler": "custom"}])", "", "/tasks/0/samplers/0: sampler name \"collect\" names Algorithm 1's runs"},
           Case{R"([{"name": "a b", "sampler": "custom"}])", "", "/tasks/0/samplers/0: sampler name \"a b\" may hold only letters"},
           Case{R"(["custom", {"sampler": "custom", "params": {"uniform_mix": 0.3}}])", "",
                "/tasks/0/samplers/1: sampler custom appears twice (also at /tasks/0/samplers/0)"},
           Case{R"([{"name": "m", "sampler": "custom"}, {"name": "m", "sampler": "gmm"}])", "", "/tasks/0/samplers/1: sampler m appears twice"},
           Case{R"([{"sampler": "custom", "sweep": {"uniform_mix": [0.1, 2]}}])", "",
                "/tasks/0/samplers/0/sweep/uniform_mix/1: sampler custom: uniform_mix: 2.000000 is outside [0, 1]"},
           Case{R"([{"sampler": "custom", "sweep": {"mix": [0.1]}}])", "", "/tasks/0/samplers/0/sweep/mix/0: sampler custom takes no parameter mix"},
           Case{R"([{"sampler": "custom", "name": "x", "sweep": {"uniform_mix": [0.1]}}])", "",
                "/tasks/0/samplers/0/name: a sweep's samplers are named from its values"},
           Case{R"([{"sampler": "custom", "params": {"draw": "alias"}, "sweep": {"uniform_mix": [0.1]}}])", "",
                "/tasks/0/samplers/0/params: a sweep sets its own parameters"},
           Case{R"([{"sampler": "custom", "sweep": {"uniform_mix": [0.1, 0.1]}}])", "",
                "/tasks/0/samplers/0: sampler custom-uniform_mix-0.1 appears twice"},
           Case{R"([{"sampler": "custom", "sweep": {}}])", "",
                "/tasks/0/samplers/0/sweep: expected an object of parameter -> non-empty array of values"},
           Case{R"([{"sampler": "custom", "sweep": {"uniform_mix": [[0.1]]}}])", "",
                "/tasks/0/samplers/0/sweep/uniform_mix/0: a sweep's values are numbers, strings or booleans (an array found); write other values as samplers"},
           Case{R"([{"sampler": "custom", "sweep": {"uniform_mix": [0.1]}, "labels": {"draw": "d"}}])", "",
                "/tasks/0/samplers/0/labels/draw: a label for a parameter the sweep does not have"},
           Case{R"([{"sampler": "custom", "params": {"uniform_mix": 0.1}, "labels": {"uniform_mix": "m"}}])", "",
                "/tasks/0/samplers/0/labels: labels name a sweep's parameters"},
           Case{u, R"(["rrt", {"name": "s", "planner": "prm"}])", "/planners/1/planner: unknown planner \"prm\""},
           Case{u, R"(["rrt", "prm"])", "/planners/1: unknown planner \"prm\""},
           Case{u, R"([{"name": "r", "planner": "rrt", "params": {"x": 1}}])", "/planners/0/params/x: planner rrt takes no parameters"},
           Case{u, R"(["rrt", {"name": "s", "planner": "sst", "params": {"selection_radius": -1}}])",
                "/planners/1/params/selection_radius: must be > 0, found -1.0 (planner s with /planner/sst of " + kSource +
                    "/scenarios/task2.json)"},
           Case{u, R"(["rrt", {"name": "s", "planner": "sst", "params": {"radius": 1}}])", "/planners/1/params/radius: unknown key \"radius\""},
           Case{u, R"(["sst", {"name": "rrt", "planner": "sst", "params": {"pruning_radius": 0.001}}])",
                "/planners/1: planner name \"rrt\" is the registry's planner rrt"},
           Case{u, R"([{"planner": "sst", "sweep": {"selection_radius": [0.01, 0]}}])",
                "/planners/0/sweep/selection_radius: must be > 0, found 0.0 (planner sst-selection_radius-0 with /planner/sst of"},
       }) {
    const std::string e = error_of_plan(plan_of(c.samplers, c.planners));
    EXPECT_NE(e.find(c.message), std::string::npos) << c.samplers << " " << c.planners << "\n  gave: " << e;
    EXPECT_NE(e.find(kPlanPath + ": "), std::string::npos) << e;  // the plan file is named
  }
  // Every problem is listed, not the first only.
  const std::string both = error_of_plan(plan_of(R"([{"name": "uniform", "sampler": "custom"}, {"sampler": "gmm", "params": {"uniform_mix": 2}}])",
                                                 R"(["rrt", {"name": "s", "planner": "prm"}])"));
  EXPECT_NE(both.find("/tasks/0/samplers/0: "), std::string::npos) << both;
  EXPECT_NE(both.find("/tasks/0/samplers/1/params/uniform_mix: "), std::string::npos) << both;
  EXPECT_NE(both.find("/planners/1/planner: "), std::string::npos) << both;
  // A planner that needs its section needs it in the scenario, whatever the plan sets.
  const std::string fixture = kSource + "/tests/data/good/fixture.json";
  const std::string lacking = error_of_plan(plan_of(
      u, R"([{"name": "s", "planner": "sst", "params": {"selection_radius": 0.01, "pruning_radius": 0.01}}])", "alias", fixture));
  EXPECT_NE(lacking.find("/tasks/0/scenario: planner sst needs its parameters at /planner/sst in " + fixture), std::string::npos) << lacking;
  // A variant's sampler configured otherwise than the task's is not the task's.
  const std::string other = error_of_plan(plan_of(R"([{"name": "m", "sampler": "custom", "params": {"uniform_mix": 0.3}}])", "", "alias",
                                                  "../task2.json",
                                                  R"([{"name": "a", "overrides": {"/planner/step_s": 0.3}, "samplers": [{"name": "m", "sampler": "custom", "params": {"uniform_mix": 0.2}}]}])"));
  EXPECT_NE(other.find("/tasks/0/variants/0/samplers: sampler m is configured otherwise in the task"), std::string::npos) << other;
  // A sweep's samplers are bounded as a sweep's variants are: 40 x 40 > 1000.
  std::string mixes, draws;
  for (int i = 1; i <= 40; ++i) {
    mixes += (i > 1 ? ", " : "") + std::to_string(i / 40.0);
    draws += std::string(i > 1 ? ", " : "") + "\"d" + std::to_string(i) + "\"";
  }
  const std::string many = error_of_plan(plan_of(R"([{"sampler": "custom", "sweep": {"uniform_mix": [)" + mixes + R"(], "draw": [)" + draws + "]}}]"));
  EXPECT_NE(many.find("/tasks/0/samplers/0/sweep: the task's samplers, this sweep's included, are more than 1000"), std::string::npos)
      << many.substr(0, 300);
}

// Committed results resume only if their run_config.json is still what the plan makes (reproduce
// compares the text): configs must leave plans of names as they were. Run from the source
// directory (ctest does), as the committed runs were: their paths are relative to it.
TEST(PlanComponents, TheCommittedPlansKeepTheirRunConfigurations) {
  ASSERT_TRUE(fs::equivalent(fs::current_path(), kSource)) << "run from " << kSource;
  const std::map<std::string, std::string> results = {{"samplers", "docs/samplers"},
                                                      {"sensitivity", "docs/sensitivity"},
                                                      {"transfer", "results/transfer"}};
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(kSource) / "scenarios" / "experiments")) {
    if (entry.path().extension() != ".json") continue;
    const std::string stem = entry.path().stem().string();
    const ExperimentPlan plan = load_experiment_plan("scenarios/experiments/" + stem + ".json");
    const OrderedJson config = run_config_json(plan, 1, 1);
    // Every plan here names its samplers and planners: they stay names, as the plan writes them.
    const Json written = Json::parse(read_text_file_or_throw(entry.path().string()));
    EXPECT_EQ(Json::parse(config["planners"].dump()), written.value("planners", Json::array({"rrt"}))) << stem;
    for (std::size_t i = 0; i < plan.tasks.size(); ++i)
      EXPECT_EQ(Json::parse(config["tasks"][i]["samplers"].dump()), written.at("tasks").at(i).at("samplers")) << stem;
    const auto dir = results.find(stem);
    if (dir == results.end()) continue;
    EXPECT_EQ(config.dump(2) + "\n", read_text_file_or_throw(kSource + "/" + dir->second + "/run_config.json")) << stem;
    ++compared;
  }
  EXPECT_EQ(compared, 3);
}

}  // namespace
