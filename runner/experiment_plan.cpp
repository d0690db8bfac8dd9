#include "runner/experiment_plan.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "core/json_reader.h"
#include "core/planning/planner_registry.h"
#include "core/samplers/sampler_registry.h"
#include "core/seeding.h"
#include "core/text_file.h"

namespace rrtbench::cli {

namespace {

[[noreturn]] void throw_diagnostics(const Diagnostics& diags) { throw std::runtime_error(diagnostics_text(diags)); }

}  // namespace

ExperimentPlan load_experiment_plan(const std::string& path) {
  auto file = read_text_file(path);
  if (auto* e = std::get_if<TextFileError>(&file)) throw_diagnostics({{path, "", e->message}});
  return load_experiment_plan_text(std::get<std::string>(file), path);
}

ExperimentPlan load_experiment_plan_text(const std::string& text, const std::string& path) {
  Diagnostics diags;
  auto fail = [&]() { throw_diagnostics(diags); };
  auto root = parse_json(text, path, diags);
  if (!root) fail();
  ExperimentPlan plan;
  plan.file = path;
  plan.content_hash = fnv1a64(text);
  const JsonContext ctx(path, diags);
  ObjectReader top(ctx, *root, "");
  if (!top.ok()) fail();
  if (auto v = top.string("name")) plan.name = *v;
  top.string("description", false);
  if (auto v = top.integer("base_seed", 0, std::numeric_limits<long long>::max()))
    plan.base_seed = static_cast<std::uint64_t>(*v);
  if (auto v = top.integer("trials", 1, 1'000'000)) plan.trials = static_cast<int>(*v);
  if (auto v = top.string("draw")) {
    if (auto d = parse_draw_method(*v))
      plan.draw = *d;
    else
      ctx.error(top.child("draw"), "unknown draw method \"" + *v + "\" (known: alias, rejection)");
  }
  if (const Json* list = top.get("planners", false)) {
    plan.planners.clear();
    if (!list->is_array() || list->empty()) ctx.error(top.child("planners"), "expected a non-empty array of planner names");
    for (std::size_t k = 0; list->is_array() && k < list->size(); ++k) {
      const std::string pp = json_pointer_child(top.child("planners"), k);
      if (!(*list)[k].is_string()) {
        ctx.error(pp, "expected a planner name");
        continue;
      }
      const std::string name = (*list)[k].get<std::string>();
      try {
        (void)planner_spec(name);
      } catch (const std::invalid_argument& e) {
        ctx.error(pp, e.what());
        continue;
      }
      if (std::find(plan.planners.begin(), plan.planners.end(), name) != plan.planners.end())
        ctx.error(pp, "planner " + name + " appears twice");
      plan.planners.push_back(name);
    }
  }
  const auto& samplers = builtin_samplers();
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  std::set<int> seen;
  std::map<std::string, std::pair<int, std::string>> scenario_names;  // name -> (task, file)
  if (const Json* tasks = top.get("tasks")) {
    if (!tasks->is_array() || tasks->empty()) {
      ctx.error(top.child("tasks"), "expected a non-empty array of tasks");
    } else {
      for (std::size_t i = 0; i < tasks->size(); ++i) {
        const std::string ptr = json_pointer_child(top.child("tasks"), i);
        ObjectReader t(ctx, (*tasks)[i], ptr);
        if (!t.ok()) continue;
        PlanTask pt;
        bool scenario_loaded = false;
        if (auto v = t.integer("task", 1, 1000)) {
          pt.task = static_cast<int>(*v);
          if (!seen.insert(pt.task).second) ctx.error(t.child("task"), "task " + std::to_string(pt.task) + " appears twice");
        }
        if (auto v = t.integer("queries", 1, 1'000'000)) pt.queries = static_cast<int>(*v);
        if (auto v = t.string("scenario")) {
          pt.scenario_file = (base / *v).lexically_normal().string();
          ScenarioLoad load = load_scenario_file(pt.scenario_file);
          for (const Diagnostic& d : load.diagnostics)
            ctx.error(t.child("scenario"), "scenario does not load: " + d.str());
          scenario_loaded = load.scenario.has_value();
          if (scenario_loaded) pt.scenario = std::move(*load.scenario);
          // A run's identity starts with its scenario's name: two tasks of one name would count
          // each other's runs.
          if (scenario_loaded) {
            const auto [other, inserted] = scenario_names.emplace(pt.scenario.name, std::pair{pt.task, pt.scenario_file});
            if (!inserted) {
              const auto& [other_task, other_file] = other->second;
              ctx.error(t.child("scenario"),
                        other_file == pt.scenario_file
                            ? pt.scenario_file + " is already task " + std::to_string(other_task)
                            : "scenario name \"" + pt.scenario.name + "\" is also the name of " + other_file +
                                  " (task " + std::to_string(other_task) + "); runs are identified by name");
            }
          }
        }
        if (const Json* s = t.get("samplers")) {
          if (!s->is_array() || s->empty()) {
            ctx.error(t.child("samplers"), "expected a non-empty array of sampler names");
          } else {
            for (std::size_t k = 0; k < s->size(); ++k) {
              const std::string sp = json_pointer_child(t.child("samplers"), k);
              if (!(*s)[k].is_string()) {
                ctx.error(sp, "expected a sampler name");
                continue;
              }
              const std::string name = (*s)[k].get<std::string>();
              if (!samplers.count(name)) {
                std::string known;
                for (const auto& [n, spec] : samplers) known += (known.empty() ? "" : ", ") + n;
                ctx.error(sp, "unknown sampler \"" + name + "\" (known: " + known + ")");
              }
              if (std::find(pt.samplers.begin(), pt.samplers.end(), name) != pt.samplers.end())
                ctx.error(sp, "sampler " + name + " appears twice");
              pt.samplers.push_back(name);
            }
          }
        }
        for (const std::string& name : plan.planners) {
          const auto spec = builtin_planners().find(name);
          if (scenario_loaded && spec != builtin_planners().end() && spec->second.needs_section &&
              !pt.scenario.planner.sections.count(name))
            ctx.error(t.child("scenario"), "planner " + name + " needs its parameters at /planner/" + name +
                                               " in " + pt.scenario_file);
        }
        t.finish();
        plan.tasks.push_back(std::move(pt));
      }
    }
  }
  top.finish();
  if (!diags.empty()) fail();
  return plan;
}

}  // namespace rrtbench::cli
