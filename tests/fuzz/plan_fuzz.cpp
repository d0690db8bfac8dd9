// libFuzzer target: `describe` and `plan` on a scenario that loads, with a tiny budget. The input
// is a scenario's text, or a JSON merge patch (RFC 7396, any object without "model") applied to
// one of the committed scenarios (tasks 1-5, chosen by the input's size), so that most inputs
// are scenarios that validate and reach the planner; when it loads, the iteration budget is cut to kMaxIterations and the
// random queries to kMaxQueries (so one input stays quick), then what `describe` computes
// (build_setup, the footprints, the random-query starts) and one plan per planner the scenario
// can run (through the engine, as runner/plan_command.cpp: uniform sampler, seed 1), with its
// run metrics, record and tree CSV. No scenario that validates may crash or hang the planner.
#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "core/json_reader.h"
#include "core/planning/planner_registry.h"
#include "core/run_metrics/run_metric.h"
#include "core/samplers/sampler.h"
#include "core/samplers/sampler_registry.h"
#include "core/scenario.h"
#include "runner/engine/engine.h"
#include "runner/engine/sink.h"
#include "runner/tree_csv.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

constexpr int kMaxIterations = 50;
constexpr int kMaxQueries = 3;

// The committed scenarios as JSON, read once.
const std::vector<rrtbench::Json>& committed_scenarios() {
  static const std::vector<rrtbench::Json> scenarios = [] {
    std::vector<rrtbench::Json> out;
    for (int task = 1; task <= 5; ++task) {
      std::ifstream in(rrtbench::fuzz::kSourceDir / "scenarios" / ("task" + std::to_string(task) + ".json"));
      out.push_back(rrtbench::Json::parse(in));
    }
    return out;
  }();
  return scenarios;
}

// The scenario text the input stands for: itself, or a committed scenario patched by it.
std::string scenario_text(const std::string& input) {
  rrtbench::Diagnostics diags;
  const auto patch = rrtbench::parse_json(input, "fuzz.json", diags);
  if (!patch || !diags.empty() || !patch->is_object() || patch->contains("model")) return input;
  rrtbench::Json base = committed_scenarios()[input.size() % committed_scenarios().size()];
  base.merge_patch(*patch);
  return base.dump();
}

// What `plan --tree-out` writes, made and dropped.
struct TreeText : rrtbench::cli::RunSink {
  void on_run(const rrtbench::cli::RunResult& r, const rrtbench::cli::RunView& run) override {
    (void)rrtbench::cli::tree_csv(run.tree, run.scenario.space, r.detail->outcome.path);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rrtbench;
  ScenarioLoad load = load_scenario_text(scenario_text(fuzz::input_text(data, size)), "fuzz.json");
  if (!load.scenario) return 0;
  Scenario s = std::move(*load.scenario);
  s.planner.max_iterations = std::min(s.planner.max_iterations, kMaxIterations);
  s.random_queries.count = std::min(s.random_queries.count, kMaxQueries);
  fuzz::expect_input_errors_only([&] {
    const ScenarioSetup setup = build_setup(s);
    // describe
    for (const State& x : {s.start, s.goal}) (void)setup.world->footprint_corners(x[0], x[1], x[2]);
    (void)state_to_json(s.space, s.start).dump();
    fuzz::expect_input_errors_only([&] {
      for (const State& x : random_query_starts(s, setup))
        (void)setup.world->footprint_corners(x[0], x[1], x[2]);
    });
    // plan: every planner the scenario can run, through the engine as `plan` runs them
    cli::RunUnit unit;
    unit.scenario = &s;
    unit.samplers = {cli::SamplerSetup{"uniform", &sampler_spec("uniform"), Json::object()}};
    for (const auto& [name, spec] : builtin_planners()) {
      const auto section = s.planner.sections.find(name);
      if (spec.needs_section && section == s.planner.sections.end()) continue;
      unit.planners.push_back(cli::PlannerSetup{
          name, &spec, section == s.planner.sections.end() ? std::nullopt : std::optional(section->second)});
    }
    std::vector<cli::EngineRun> runs;
    for (int p = 0; p < static_cast<int>(unit.planners.size()); ++p)
      runs.push_back(cli::EngineRun{0, p, 0, cli::RunKey{s.name, "base", unit.planners[p].name, "uniform", -1, -1}, 1});
    cli::RunEngine engine({unit}, 1);
    TreeText trees;
    for (const cli::RunResult& r : engine.run(runs, {&trees})) (void)cli::result_to_json(r, s.space).dump();
  });
  return 0;
}
