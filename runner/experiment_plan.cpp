#include "runner/experiment_plan.h"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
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

// The most variants a task may have, a sweep's included: a grid's product grows fast, and every
// variant holds a scenario (and later a collection).
constexpr std::size_t kMaxVariants = 1000;

// A scenario file's JSON, or nothing with the problem recorded at `at`.
std::optional<Json> scenario_json(const JsonContext& ctx, const std::string& file, const std::string& at) {
  auto text = read_text_file(file);
  if (auto* e = std::get_if<TextFileError>(&text)) {
    ctx.error(at, "scenario does not load: " + file + ": " + e->message);
    return std::nullopt;
  }
  Diagnostics problems;
  auto j = parse_json(std::get<std::string>(text), file, problems);
  for (const Diagnostic& d : problems) ctx.error(at, "scenario does not load: " + d.str());
  if (!problems.empty()) return std::nullopt;
  return j;
}

// Sets each field of `overrides` (JSON pointer -> value) in `scenario`. A pointer must name a
// field that is there, or a new key of an object that is there (the scenario's own checks then
// say whether that key is known): a misspelt path must never add a field nobody reads.
// `reported`: the problems already said, so a sweep's cells do not repeat a pointer's.
bool apply_overrides(const JsonContext& ctx, Json& scenario, const Json& overrides, const std::string& at,
                     const std::string& file, std::set<std::string>& reported) {
  bool ok = true;
  for (const auto& [pointer, value] : overrides.items()) {
    const std::string where = json_pointer_child(at, pointer);
    auto say = [&](const std::string& message) {
      if (reported.insert(where + ": " + message).second) ctx.error(where, message);
    };
    try {
      const Json::json_pointer p(pointer);
      if (p.empty()) {
        say("an override must name a field, not the whole scenario");
        ok = false;
        continue;
      }
      if (p == Json::json_pointer("/name")) {
        say("a variant keeps its task's name (runs are identified by it); name the variant instead");
        ok = false;
        continue;
      }
      if (!scenario.contains(p) && !(scenario.contains(p.parent_pointer()) && scenario.at(p.parent_pointer()).is_object())) {
        say("no field " + pointer + " in " + file + ", nor an object " + p.parent_pointer().to_string() +
                             " to add it to");
        ok = false;
        continue;
      }
      scenario[p] = value;
    } catch (const Json::exception&) {
      say("\"" + pointer + "\" is not a JSON pointer to a field (RFC 6901: \"/planner/step_s\")");
      ok = false;
    }
  }
  return ok;
}

// A sweep value in a variant's name: numbers and booleans as JSON writes them, strings as they are.
std::optional<std::string> value_label(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number() || v.is_boolean()) return v.dump();
  return std::nullopt;
}

// What a sweep's messages call its keys and what it makes: a variant sweep's are pointers and
// variants, a sampler's or planner's sweep's are parameters and samplers or planners.
struct SweepTerms {
  std::string key;
  std::string made;
};

// A sweep's key in its cells' names: its label, else its last pointer token (the whole of a
// parameter's name).
std::string sweep_label(const std::string& key, const Json* labels) {
  if (labels && labels->is_object() && labels->contains(key) && labels->at(key).is_string())
    return labels->at(key).get<std::string>();
  return key.substr(key.rfind('/') + 1);
}

// One cell of a sweep: LABEL-VALUE per key joined by "--", and key -> value.
struct SweepCell {
  std::string name;
  Json values = Json::object();
};

// The cells of `sweep` ({key: [values]}, at `at`) with `labels` ({key: label}, at `labels_at`,
// or null): the product of its keys' values, the first key outermost. Nothing, the problems
// reported, when it is malformed or would make more than `room` cells (`too_many` then says so).
std::optional<std::vector<SweepCell>> sweep_cells(const JsonContext& ctx, const Json& sweep, const Json* labels,
                                                  const std::string& at, const std::string& labels_at,
                                                  const SweepTerms& terms, std::size_t room, const std::string& too_many) {
  if (labels && !labels->is_object()) {
    ctx.error(labels_at, "expected an object of " + terms.key + " -> label");
    labels = nullptr;
  }
  if (!sweep.is_object() || sweep.empty()) {
    ctx.error(at, "expected an object of " + terms.key + " -> non-empty array of values");
    return std::nullopt;
  }
  std::vector<SweepCell> grid = {{"", Json::object()}};
  bool ok = true;
  for (const auto& [key, values] : sweep.items()) {
    const std::string sp = json_pointer_child(at, key);
    if (!values.is_array() || values.empty()) {
      ctx.error(sp, "expected a non-empty array of values");
      ok = false;
      continue;
    }
    if (labels && labels->contains(key) && !labels->at(key).is_string())
      ctx.error(json_pointer_child(labels_at, key), "expected a label (a string)");
    const std::string label = sweep_label(key, labels);
    std::vector<std::string> texts;
    for (std::size_t k = 0; k < values.size(); ++k) {
      const auto text = value_label(values[k]);
      if (!text)
        ctx.error(json_pointer_child(sp, k), "a sweep's values are numbers, strings or booleans (" +
                                                 std::string(json_type_name(values[k])) + " found); write other values as " +
                                                 terms.made + " of their own");
      texts.push_back(text.value_or(""));
      ok = ok && text.has_value();
    }
    if (!ok || grid.size() * values.size() > room) {
      if (ok) ctx.error(at, too_many);
      ok = false;
      break;
    }
    std::vector<SweepCell> next;
    for (const SweepCell& cell : grid)
      for (std::size_t k = 0; k < values.size(); ++k) {
        SweepCell c = cell;
        c.name += (c.name.empty() ? "" : "--") + label + "-" + texts[k];
        c.values[key] = values[k];
        next.push_back(std::move(c));
      }
    grid = std::move(next);
  }
  if (labels)
    for (const auto& [key, label] : labels->items())
      if (!sweep.contains(key))
        ctx.error(json_pointer_child(labels_at, key), "a label for a " + terms.key + " the sweep does not have");
  if (!ok) return std::nullopt;
  return grid;
}

// What a variant entry of a plan says, before it is made into a scenario.
struct VariantSpec {
  std::string name;
  std::string at;    // its place in the plan, for messages
  std::string overrides_at;  // where its pointers are written: its "overrides", or its sweep's "sweep"
  std::string file;  // the scenario file it is made from
  Json overrides = Json::object();
  std::string factor;
  Json level;
  std::optional<std::vector<std::string>> samplers;
};

// A "samplers" list at `at`: a non-empty array of names, each once; `problem(name)` says what
// else is wrong with a name ("" for nothing).
std::vector<std::string> read_sampler_names(const JsonContext& ctx, const Json& list, const std::string& at,
                                            const std::function<std::string(const std::string&)>& problem) {
  std::vector<std::string> names;
  if (!list.is_array() || list.empty()) {
    ctx.error(at, "expected a non-empty array of sampler names");
    return names;
  }
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string sp = json_pointer_child(at, k);
    if (!list[k].is_string()) {
      ctx.error(sp, "expected a sampler name");
      continue;
    }
    const std::string name = list[k].get<std::string>();
    if (const std::string p = problem(name); !p.empty()) ctx.error(sp, p);
    if (std::find(names.begin(), names.end(), name) != names.end()) ctx.error(sp, "sampler " + name + " appears twice");
    names.push_back(name);
  }
  return names;
}

// A variant's "samplers", a subset of the task's (checked when the variant is made).
std::optional<std::vector<std::string>> read_variant_samplers(ObjectReader& v) {
  const Json* list = v.get("samplers", false);
  if (!list) return std::nullopt;
  return read_sampler_names(v.context(), *list, v.child("samplers"), [](const std::string&) { return std::string(); });
}

// The entries of /tasks/i/variants: {"name", "scenario"?, "overrides"?} one by one, or
// {"sweep": {pointer: [values]}, "labels"?: {pointer: label}, "scenario"?} for the product of
// the sweep's values, each named LABEL-VALUE (the label defaults to the pointer's last token),
// joined by "--" in the pointers' order.
std::vector<VariantSpec> read_variant_specs(const JsonContext& ctx, const Json& list, const std::string& at,
                                            const std::string& task_file, const std::filesystem::path& base) {
  std::vector<VariantSpec> specs;
  if (!list.is_array()) {
    ctx.error(at, "expected an array of variants");
    return specs;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string vp = json_pointer_child(at, i);
    ObjectReader v(ctx, list[i], vp);
    if (!v.ok()) continue;
    std::string file = task_file;
    if (auto f = v.string("scenario", false)) file = (base / *f).lexically_normal().string();
    if (v.has("sweep")) {
      const Json* sweep = v.get("sweep");
      const Json* labels = v.get("labels", false);
      if (v.has("name")) ctx.error(v.child("name"), "a sweep's variants are named from its values; give \"labels\" instead");
      if (v.has("level")) ctx.error(v.child("level"), "a sweep's levels are its values");
      const std::optional<std::string> factor = v.string("factor", false);
      const auto samplers = read_variant_samplers(v);
      if (v.has("overrides")) ctx.error(v.child("overrides"), "a sweep sets its own fields; write fixed ones as a variant of their own");
      v.finish();
      const auto cells = sweep_cells(ctx, *sweep, labels, v.child("sweep"), v.child("labels"), {"pointer", "variants"},
                                     kMaxVariants - specs.size(),
                                     "the task's variants, this sweep's included, are more than " + std::to_string(kMaxVariants));
      if (!cells) continue;
      const bool one_pointer = sweep->size() == 1;
      for (const SweepCell& cell : *cells) {
        // One pointer: the factor is its label and the level its value; a grid's cells are levels
        // of the whole grid.
        Json level = one_pointer ? cell.values.begin().value() : Json(cell.name);
        specs.push_back({cell.name, vp, vp + "/sweep", file, cell.values,
                         factor.value_or(one_pointer ? sweep_label(sweep->begin().key(), labels) : cell.name),
                         std::move(level), samplers});
      }
      continue;
    }
    if (specs.size() >= kMaxVariants) {
      ctx.error(vp, "the task's variants are more than " + std::to_string(kMaxVariants));
      break;
    }
    VariantSpec spec{"", vp, vp + "/overrides", file, Json::object(), "", Json(), std::nullopt};
    spec.samplers = read_variant_samplers(v);
    if (auto n = v.string("name")) spec.name = *n;
    spec.factor = v.string("factor", false).value_or(spec.name);
    if (const Json* l = v.get("level", false)) {
      if (l->is_string() || l->is_number() || l->is_boolean()) spec.level = *l;
      else ctx.error(v.child("level"), "expected a number, string or boolean");
    }
    if (spec.level.is_null()) spec.level = spec.name;
    if (const Json* o = v.get("overrides", false)) {
      if (o->is_object()) spec.overrides = *o;
      else ctx.error(v.child("overrides"), "expected an object of pointer -> value");
    }
    if (!v.has("scenario") && !v.has("overrides"))
      ctx.error(vp, "a variant needs \"overrides\", a \"scenario\" of its own, or both (or is a \"sweep\")");
    v.finish();
    specs.push_back(std::move(spec));
  }
  return specs;
}

// Each spec made into a scenario and checked as one: the same checks as a scenario file.
void make_variants(const JsonContext& ctx, const std::vector<VariantSpec>& specs, PlanTask& task) {
  const std::string base_name = task.base().scenario.name;  // (variants grows below)
  std::map<std::string, std::string> where;  // name -> place in the plan
  std::set<std::string> reported;            // override problems said once, not per sweep cell
  for (const VariantSpec& spec : specs) {
    const std::string named = spec.at + " (variant " + spec.name + ")";
    const bool json_like = spec.name.size() >= 5 && spec.name.compare(spec.name.size() - 5, 5, ".json") == 0;
    if (!is_safe_name(spec.name) || spec.name == kBaseVariant || json_like) {
      ctx.error(spec.at, "variant name " + Json(spec.name).dump() +
                             (spec.name == kBaseVariant ? " is the task's scenario as written"
                              : json_like ? " ends in .json, as the distribution files beside its directory do"
                                          : " may hold only letters, digits, '_', '.' and '-', at most " +
                                                std::to_string(kMaxNameLength) + " of them (it names files and CSV fields)"));
      continue;
    }
    if (const auto [it, inserted] = where.emplace(spec.name, spec.at); !inserted) {
      ctx.error(spec.at, "variant " + spec.name + " is also made at " + it->second);
      continue;
    }
    auto j = scenario_json(ctx, spec.file, named);
    if (!j) continue;
    if (!j->is_object()) {
      ctx.error(named, "scenario does not load: " + spec.file + ": not a JSON object");
      continue;
    }
    if (!apply_overrides(ctx, *j, spec.overrides, spec.overrides_at, spec.file, reported)) continue;
    (*j)["name"] = base_name;  // one task, one name: runs, tables and distributions group by it
    PlanVariant pv;
    pv.name = spec.name;
    pv.scenario_file = spec.file;
    pv.overrides = spec.overrides;
    pv.factor = spec.factor;
    pv.level = spec.level;
    pv.samplers = task.samplers;
    if (spec.samplers) {
      for (const std::string& n : *spec.samplers)
        if (std::find(task.samplers.begin(), task.samplers.end(), n) == task.samplers.end())
          ctx.error(spec.at + "/samplers", "sampler " + n + " is not one of the task's");
      std::erase_if(pv.samplers, [&](const std::string& n) {
        return std::find(spec.samplers->begin(), spec.samplers->end(), n) == spec.samplers->end();
      });
    }
    pv.text = j->dump(2) + "\n";
    ScenarioLoad load = load_scenario_text(pv.text, spec.file + " as variant " + spec.name);
    for (const Diagnostic& d : load.diagnostics) ctx.error(named, "does not load: " + d.str());
    if (!load.scenario) continue;
    pv.scenario = std::move(*load.scenario);
    task.variants.push_back(std::move(pv));
  }
}

}  // namespace

bool PlanVariant::runs_sampler(const std::string& name) const {
  return std::find(samplers.begin(), samplers.end(), name) != samplers.end();
}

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
        if (t.has("trials"))
          if (auto v = t.integer("trials", 1, 1'000'000)) pt.trials = static_cast<int>(*v);
        pt.variants.emplace_back();
        PlanVariant& base_variant = pt.variants.front();
        if (auto v = t.string("scenario")) {
          base_variant.scenario_file = (base / *v).lexically_normal().string();
          ScenarioLoad load = load_scenario_file(base_variant.scenario_file);
          for (const Diagnostic& d : load.diagnostics)
            ctx.error(t.child("scenario"), "scenario does not load: " + d.str());
          scenario_loaded = load.scenario.has_value();
          if (scenario_loaded) base_variant.scenario = std::move(*load.scenario);
          // A run's identity starts with its scenario's name: two tasks of one name would count
          // each other's runs.
          if (scenario_loaded) {
            const auto [other, inserted] =
                scenario_names.emplace(base_variant.scenario.name, std::pair{pt.task, base_variant.scenario_file});
            if (!inserted) {
              const auto& [other_task, other_file] = other->second;
              ctx.error(t.child("scenario"),
                        other_file == base_variant.scenario_file
                            ? base_variant.scenario_file + " is already task " + std::to_string(other_task)
                            : "scenario name \"" + base_variant.scenario.name + "\" is also the name of " + other_file +
                                  " (task " + std::to_string(other_task) + "); runs are identified by name");
            }
          }
        }
        if (const Json* s = t.get("samplers"))
          pt.samplers = read_sampler_names(ctx, *s, t.child("samplers"), [&](const std::string& name) {
            if (samplers.count(name)) return std::string();
            std::string known;
            for (const auto& [n, spec] : samplers) known += (known.empty() ? "" : ", ") + n;
            return "unknown sampler \"" + name + "\" (known: " + known + ")";
          });
        pt.variants.front().samplers = pt.samplers;
        if (const Json* list = t.get("variants", false)) {
          const auto specs = read_variant_specs(ctx, *list, t.child("variants"), pt.base().scenario_file, base);
          if (scenario_loaded) make_variants(ctx, specs, pt);
        }
        for (const std::string& name : plan.planners) {
          const auto spec = builtin_planners().find(name);
          if (!scenario_loaded || spec == builtin_planners().end() || !spec->second.needs_section) continue;
          for (const PlanVariant& pv : pt.variants)
            if (!pv.scenario.planner.sections.count(name))
              ctx.error(t.child("scenario"), "planner " + name + " needs its parameters at /planner/" + name + " in " +
                                                 pv.scenario_file + (pv.is_base() ? "" : " (variant " + pv.name + ")"));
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
