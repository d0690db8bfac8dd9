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
#include "runner/engine/planners.h"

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
  std::optional<std::vector<ComponentConfig>> samplers;  // a name alone as {NAME, "", {}}
};

// The most samplers a task, or planners a plan, may have, sweeps included: a grid's product
// grows fast, and reproduce builds every sampler on every variant before any run.
constexpr std::size_t kMaxComponents = 1000;

// The registry a plan's list of samplers or planners is read against.
struct ComponentRegistry {
  std::string kind;  // "sampler" or "planner": an entry's key, and the word in messages
  std::string list;  // "the task's samplers", "the plan's planners"
  std::set<std::string> names;
  std::map<std::string, std::string> reserved;  // names no entry may take -> why
  // Why `key`: `value` is not a parameter of `component` (a registry name), or nothing: what can
  // be told before any scenario is known.
  std::function<std::optional<std::string>(const std::string& component, const std::string& key, const Json& value)>
      check_param;
  // The params a config keeps, from those an entry gives (each passed check_param).
  std::function<Json(const std::string& component, const Json& given)> resolve;
};

ComponentRegistry sampler_registry(DrawMethod draw) {
  ComponentRegistry r;
  r.kind = "sampler";
  r.list = "the task's samplers";
  for (const auto& [name, spec] : builtin_samplers()) r.names.insert(name);
  r.reserved["collect"] = "names Algorithm 1's runs (their seeds)";
  r.check_param = [](const std::string& component, const std::string& key, const Json& value) -> std::optional<std::string> {
    Json one = Json::object();
    one[key] = value;
    try {
      (void)sampler_spec(component).resolve_params(one);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return std::nullopt;
  };
  r.resolve = [draw](const std::string& component, const Json& given) { return sampler_params(component, given, draw); };
  return r;
}

ComponentRegistry planner_registry() {
  ComponentRegistry r;
  r.kind = "planner";
  r.list = "the plan's planners";
  for (const auto& [name, spec] : registered_planners()) r.names.insert(name);
  // A planner's parameters are checked with each scenario's section (check_planners).
  r.check_param = [](const std::string& component, const std::string&, const Json&) -> std::optional<std::string> {
    if (registered_planner(component).check_section) return std::nullopt;
    return "planner " + component + " takes no parameters";
  };
  r.resolve = [](const std::string&, const Json& given) { return given; };
  return r;
}

std::string unknown_component(const ComponentRegistry& r, const std::string& name) {
  std::string known;
  for (const std::string& n : r.names) known += (known.empty() ? "" : ", ") + n;
  return "unknown " + r.kind + " \"" + name + "\" (known: " + known + ")";
}

// A config and where the plan makes it.
struct PlacedComponent {
  ComponentConfig config;
  std::string at;         // its entry
  std::string params_at;  // where its parameters are written: the entry's "params" or "sweep"
};

// The configs an entry at `at` makes: NAME; {"name"?, KIND, "params"?} (named KIND by default);
// or {KIND, "sweep": {param: [values]}, "labels"?}, the product of the values, each named
// KIND-LABEL-VALUE joined by "--" as a variant sweep's. None when the entry has a problem
// (reported); at most `room`.
std::vector<PlacedComponent> read_component_entry(const JsonContext& ctx, const Json& entry, const std::string& at,
                                                  const ComponentRegistry& reg, std::size_t room) {
  if (entry.is_string()) {
    const std::string name = entry.get<std::string>();
    if (!reg.names.count(name)) {
      ctx.error(at, unknown_component(reg, name));
      return {};
    }
    return {{{name, name, reg.resolve(name, Json::object())}, at, at}};
  }
  if (!entry.is_object()) {
    ctx.error(at, "expected a " + reg.kind + " name, {\"name\", \"" + reg.kind + "\", \"params\"} or {\"" + reg.kind +
                      "\", \"sweep\"}");
    return {};
  }
  ObjectReader r(ctx, entry, at);
  const std::optional<std::string> component = r.string(reg.kind);
  const std::optional<std::string> name = r.string("name", false);
  const Json* params = r.get("params", false);
  const Json* sweep = r.get("sweep", false);
  const Json* labels = r.get("labels", false);
  r.finish();
  if (!component) return {};
  if (!reg.names.count(*component)) {
    ctx.error(r.child(reg.kind), unknown_component(reg, *component));
    return {};
  }
  bool ok = true;
  auto check = [&](const std::string& key, const Json& value, const std::string& where) {
    if (const auto why = reg.check_param(*component, key, value)) {
      ctx.error(where, *why);
      ok = false;
    }
  };
  if (!sweep) {
    if (labels) ctx.error(r.child("labels"), "labels name a sweep's parameters, and there is no \"sweep\"");
    if (params && !params->is_object()) {
      ctx.error(r.child("params"), "expected an object of parameter -> value");
      return {};
    }
    const Json given = params ? *params : Json::object();
    for (const auto& [key, value] : given.items()) check(key, value, json_pointer_child(r.child("params"), key));
    if (!ok || labels) return {};
    return {{{name.value_or(*component), *component, reg.resolve(*component, given)}, at, r.child("params")}};
  }
  if (name) ctx.error(r.child("name"), "a sweep's " + reg.kind + "s are named from its values; give \"labels\" instead");
  if (params) ctx.error(r.child("params"), "a sweep sets its own parameters; give a fixed one as a sweep of one value");
  const auto cells = sweep_cells(ctx, *sweep, labels, r.child("sweep"), r.child("labels"), {"parameter", reg.kind + "s"}, room,
                                 reg.list + ", this sweep's included, are more than " + std::to_string(kMaxComponents));
  if (!cells) return {};
  for (const auto& [key, values] : sweep->items())
    for (std::size_t k = 0; k < values.size(); ++k)
      check(key, values[k], json_pointer_child(json_pointer_child(r.child("sweep"), key), k));
  if (!ok || name || params) return {};
  std::vector<PlacedComponent> out;
  for (const SweepCell& cell : *cells)
    out.push_back({{*component + "-" + cell.name, *component, reg.resolve(*component, cell.values)}, at, r.child("sweep")});
  return out;
}

// A list of samplers or planners at `at`: a non-empty array of entries, every name safe, once,
// and no registry entry's but its own component's (a plain name's runs would be taken for it).
// `by_name`: a string names one of the task's samplers, whatever it configures ({NAME, "", {}}).
std::vector<PlacedComponent> read_components(const JsonContext& ctx, const Json& list, const std::string& at,
                                             const ComponentRegistry& reg, bool by_name = false) {
  std::vector<PlacedComponent> out;
  if (!list.is_array() || list.empty()) {
    ctx.error(at, "expected a non-empty array of " + reg.kind + "s (names or objects)");
    return out;
  }
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string ep = json_pointer_child(at, k);
    if (out.size() >= kMaxComponents) {
      ctx.error(ep, reg.list + " are more than " + std::to_string(kMaxComponents));
      break;
    }
    std::vector<PlacedComponent> made;
    if (by_name && list[k].is_string()) made.push_back({{list[k].get<std::string>(), "", Json::object()}, ep, ep});
    else made = read_component_entry(ctx, list[k], ep, reg, kMaxComponents - out.size());
    for (PlacedComponent& c : made) {
      const std::string& n = c.config.name;
      const auto first = std::find_if(out.begin(), out.end(), [&](const PlacedComponent& o) { return o.config.name == n; });
      const auto reserved = reg.reserved.find(n);
      if (!is_safe_name(n))
        ctx.error(ep, reg.kind + " name " + Json(n).dump() + " may hold only letters, digits, '_', '.' and '-', at most " +
                          std::to_string(kMaxNameLength) + " of them (it names runs in CSV fields)");
      else if (!c.config.component.empty() && n != c.config.component && reg.names.count(n))
        ctx.error(ep, reg.kind + " name \"" + n + "\" is the registry's " + reg.kind + " " + n + ", for which runs of " +
                          c.config.component + " would be taken");
      else if (reserved != reg.reserved.end())
        ctx.error(ep, reg.kind + " name \"" + n + "\" " + reserved->second);
      else if (first != out.end())
        ctx.error(ep, reg.kind + " " + n + " appears twice" + (first->at == ep ? "" : " (also at " + first->at + ")"));
      else
        out.push_back(std::move(c));
    }
  }
  return out;
}

std::vector<ComponentConfig> configs(const std::vector<PlacedComponent>& placed) {
  std::vector<ComponentConfig> out;
  for (const PlacedComponent& p : placed) out.push_back(p.config);
  return out;
}

// A variant's "samplers": the task's samplers it runs, each by name or configured as the task
// configures it (checked when the variant is made).
std::optional<std::vector<ComponentConfig>> read_variant_samplers(ObjectReader& v, const ComponentRegistry& samplers) {
  const Json* list = v.get("samplers", false);
  if (!list) return std::nullopt;
  return configs(read_components(v.context(), *list, v.child("samplers"), samplers, true));
}

// The entries of /tasks/i/variants: {"name", "scenario"?, "overrides"?} one by one, or
// {"sweep": {pointer: [values]}, "labels"?: {pointer: label}, "scenario"?} for the product of
// the sweep's values, each named LABEL-VALUE (the label defaults to the pointer's last token),
// joined by "--" in the pointers' order.
std::vector<VariantSpec> read_variant_specs(const JsonContext& ctx, const Json& list, const std::string& at,
                                            const std::string& task_file, const std::filesystem::path& base,
                                            const ComponentRegistry& sampler_reg) {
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
      const auto samplers = read_variant_samplers(v, sampler_reg);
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
    spec.samplers = read_variant_samplers(v, sampler_reg);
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
      for (const ComponentConfig& c : *spec.samplers) {
        const auto it = std::find_if(task.samplers.begin(), task.samplers.end(),
                                     [&](const ComponentConfig& s) { return s.name == c.name; });
        if (it == task.samplers.end())
          ctx.error(spec.at + "/samplers", "sampler " + c.name + " is not one of the task's");
        else if (!c.component.empty() && (c.component != it->component || c.params != it->params))
          ctx.error(spec.at + "/samplers", "sampler " + c.name + " is configured otherwise in the task; name it alone");
      }
      const std::vector<std::string> kept = names(*spec.samplers);
      std::erase_if(pv.samplers, [&](const ComponentConfig& c) {
        return std::find(kept.begin(), kept.end(), c.name) == kept.end();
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

// Every planner with every variant of the task: a section where the planner needs one, and the
// section with the plan's params valid (its problems said where the params are written, once).
void check_planners(const JsonContext& ctx, const std::vector<PlacedComponent>& planners, const PlanTask& task,
                    const std::string& scenario_at) {
  std::set<std::string> reported;
  auto say = [&](const std::string& at, const std::string& message, const std::string& context) {
    if (reported.insert(at + ": " + message).second) ctx.error(at, message + context);
  };
  for (const PlacedComponent& p : planners) {
    const std::string& component = p.config.component;
    const PlannerSpec& spec = registered_planner(component);
    const std::string& section = spec.section_name();
    for (const PlanVariant& pv : task.variants) {
      const std::string of = pv.scenario_file + (pv.is_base() ? "" : " (variant " + pv.name + ")");
      if (spec.needs_section && !pv.scenario.planner.sections.count(section)) {
        say(scenario_at, "planner " + component + " needs its parameters at /planner/" + section + " in " + of, "");
        continue;
      }
      if (p.config.params.empty() || !spec.check_section) continue;  // (a planner without: said when read)
      Diagnostics found;
      spec.check_section(JsonContext(ctx.file(), found), *planner_section(p.config, pv.scenario), p.params_at,
                         pv.scenario.space);
      for (const Diagnostic& d : found)
        say(d.pointer, d.message, " (planner " + p.config.name + " with /planner/" + section + " of " + of + ")");
    }
  }
}

}  // namespace

std::vector<std::string> names(const std::vector<ComponentConfig>& configs) {
  std::vector<std::string> out;
  for (const ComponentConfig& c : configs) out.push_back(c.name);
  return out;
}

Json sampler_params(const std::string& component, const Json& given, DrawMethod draw) {
  const SamplerSpec& spec = sampler_spec(component);
  Json params = given;
  // The plan's draw is the default of every sampler that draws bins, unless the entry sets it.
  const bool draws = std::any_of(spec.params.begin(), spec.params.end(), [](const SamplerParam& p) { return p.name == "draw"; });
  if (draws && params.is_object() && !params.contains("draw")) params["draw"] = draw_method_name(draw);
  return spec.resolve_params(params);
}

std::optional<Json> planner_section(const ComponentConfig& planner, const Scenario& scenario) {
  const auto& sections = scenario.planner.sections;
  const auto section = sections.find(registered_planner(planner.component).section_name());
  if (section == sections.end() && planner.params.empty()) return std::nullopt;
  Json merged = section == sections.end() ? Json::object() : section->second;
  for (const auto& [key, value] : planner.params.items()) merged[key] = value;
  return merged;
}

bool PlanVariant::runs_sampler(const std::string& name) const {
  return std::any_of(samplers.begin(), samplers.end(), [&](const ComponentConfig& c) { return c.name == name; });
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
  const ComponentRegistry sampler_reg = sampler_registry(plan.draw);
  std::vector<PlacedComponent> planners = {{plan.planners.front(), "", ""}};  // the default has no params
  if (const Json* list = top.get("planners", false)) {
    planners = read_components(ctx, *list, top.child("planners"), planner_registry());
    plan.planners = configs(planners);
  }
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
        if (const Json* s = t.get("samplers")) pt.samplers = configs(read_components(ctx, *s, t.child("samplers"), sampler_reg));
        pt.variants.front().samplers = pt.samplers;
        if (const Json* list = t.get("variants", false)) {
          const auto specs = read_variant_specs(ctx, *list, t.child("variants"), pt.base().scenario_file, base, sampler_reg);
          if (scenario_loaded) make_variants(ctx, specs, pt);
        }
        if (scenario_loaded) check_planners(ctx, planners, pt, t.child("scenario"));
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
