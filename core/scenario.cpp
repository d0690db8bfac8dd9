#include "core/scenario.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "core/hashing.h"
#include "core/text_file.h"
#include "core/planning/planner_registry.h"

namespace rrtbench {
namespace {

constexpr int kMaxInputs = 1024;
constexpr long long kMaxIterations = 100'000'000;

std::string num(double v) { return Json(v).dump(); }

}  // namespace

bool is_safe_name(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameLength || name == "." || name == "..") return false;
  for (char c : name)
    if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-'))
      return false;
  return true;
}

namespace {

// Reads {"x_m": v, ...}: exactly the model's coordinates, each a finite number.
std::optional<State> read_state(ObjectReader& parent, const std::string& key,
                                const std::vector<std::string>& names) {
  const Json* j = parent.get(key);
  if (!j) return std::nullopt;
  ObjectReader r(parent.context(), *j, parent.child(key));
  if (!r.ok()) return std::nullopt;
  State s{};
  bool ok = true;
  for (std::size_t i = 0; i < names.size(); ++i) {
    auto v = r.number(names[i]);
    if (v)
      s[i] = *v;
    else
      ok = false;
  }
  r.finish();
  return ok ? std::optional<State>(s) : std::nullopt;
}

std::optional<Vec2> read_point(const JsonContext& ctx, const Json& j, const std::string& ptr) {
  if (!j.is_array() || j.size() != 2) {
    ctx.error(ptr, "expected a point [x, y]");
    return std::nullopt;
  }
  auto x = ctx.number(j[0], json_pointer_child(ptr, 0));
  auto y = ctx.number(j[1], json_pointer_child(ptr, 1));
  if (!x || !y) return std::nullopt;
  return Vec2{*x, *y};
}

class Loader {
 public:
  Loader(const std::string& file, Diagnostics& out) : ctx_(file, out), models_(builtin_models()) {}

  std::optional<Scenario> load(const Json& root) {
    ObjectReader top(ctx_, root, "");
    if (!top.ok()) return std::nullopt;
    Scenario s;
    s.file = ctx_.file();
    if (auto v = top.string("name")) {
      // The name becomes a file name (distributions/NAME.json) and a CSV field, unquoted.
      if (is_safe_name(*v))
        s.name = *v;
      else
        ctx_.error(top.child("name"), "name " + Json(*v).dump() +
                                          " may hold only letters, digits, '_', '.' and '-', at most " +
                                          std::to_string(kMaxNameLength) + " of them (it names files and CSV fields)");
    }
    if (auto v = top.string("description", false)) s.description = *v;
    read_world(top, s);
    read_robot(top, s);
    const bool model_ok = read_model(top, s);
    if (model_ok) {
      read_state_bounds(top, s);
      read_metric(top, s);
      read_planner(top, s);
      read_query(top, s);
      read_random_queries(top, s);
    } else {
      // Without a model the coordinates are unknown; mark the dependent sections as read so
      // only the model's own problem is reported.
      for (const char* k : {"state_bounds", "metric", "planner", "query", "random_queries"})
        top.get(k, false);
    }
    read_collection(top, s);
    top.finish();
    if (ctx_.error_count() == 0) check_queries(s);
    if (ctx_.error_count() != 0) return std::nullopt;
    return s;
  }

 private:
  void read_world(ObjectReader& top, Scenario& s) {
    const Json* j = top.get("world");
    if (!j) return;
    ObjectReader w(ctx_, *j, top.child("world"));
    if (!w.ok()) return;
    if (const Json* b = w.get("bounds_m")) {
      ObjectReader br(ctx_, *b, w.child("bounds_m"));
      if (br.ok()) {
        const Json* lo = br.get("min");
        const Json* hi = br.get("max");
        std::optional<Vec2> pl, ph;
        if (lo) pl = read_point(ctx_, *lo, br.child("min"));
        if (hi) ph = read_point(ctx_, *hi, br.child("max"));
        if (pl && ph) {
          if (!(pl->x < ph->x) || !(pl->y < ph->y))
            ctx_.error(w.child("bounds_m"), "lower bound must be < upper bound in x and y");
          else
            s.world_bounds = {pl->x, pl->y, ph->x, ph->y};
        }
        br.finish();
      }
    }
    if (const Json* obs = w.get("obstacles")) {
      const std::string ptr = w.child("obstacles");
      if (!obs->is_array()) {
        ctx_.error(ptr, "expected an array of obstacles");
      } else {
        for (std::size_t i = 0; i < obs->size(); ++i) read_obstacle((*obs)[i], json_pointer_child(ptr, i), s);
      }
    }
    w.finish();
  }

  void read_obstacle(const Json& j, const std::string& ptr, Scenario& s) {
    ObjectReader o(ctx_, j, ptr);
    if (!o.ok()) return;
    std::string name = o.string("name", false).value_or("");
    if (const Json* poly = o.get("polygon_m")) {
      const std::string pptr = o.child("polygon_m");
      if (!poly->is_array()) {
        ctx_.error(pptr, "expected an array of [x, y] vertices");
      } else {
        Obstacle ob;
        bool ok = true;
        for (std::size_t k = 0; k < poly->size(); ++k) {
          auto p = read_point(ctx_, (*poly)[k], json_pointer_child(pptr, k));
          if (p)
            ob.polygon.push_back(*p);
          else
            ok = false;
        }
        if (ok) {
          if (auto defect = polygon_defect(ob.polygon)) {
            ctx_.error(pptr, *defect);
          } else {
            s.obstacles.push_back(std::move(ob));
            s.obstacle_names.push_back(name);
          }
        }
      }
    }
    o.finish();
  }

  void read_robot(ObjectReader& top, Scenario& s) {
    const Json* j = top.get("robot");
    if (!j) return;
    ObjectReader r(ctx_, *j, top.child("robot"));
    if (!r.ok()) return;
    auto len = r.positive("length_m");
    auto wid = r.positive("width_m");
    auto rear = r.number("rear_overhang_m");
    if (len) s.footprint.length_m = *len;
    if (wid) s.footprint.width_m = *wid;
    if (rear) {
      if (len && !(*rear >= 0.0 && *rear <= *len))
        ctx_.error(r.child("rear_overhang_m"), "must be in [0, length_m]");
      else
        s.footprint.rear_overhang_m = *rear;
    }
    r.finish();
  }

  bool read_model(ObjectReader& top, Scenario& s) {
    const Json* j = top.get("model");
    if (!j) return false;
    ObjectReader m(ctx_, *j, top.child("model"));
    if (!m.ok()) return false;
    const std::size_t errors_before = ctx_.error_count();
    auto type = m.string("type");
    if (!type) {
      m.get("params", false);
      m.get("inputs", false);
      m.finish();
      return false;
    }
    const auto it = models_.find(*type);
    if (it == models_.end()) {
      std::string known;
      for (const auto& [name, spec] : models_) known += (known.empty() ? "" : ", ") + name;
      ctx_.error(m.child("type"), "unknown model \"" + *type + "\" (known: " + known + ")");
      m.get("params", false);
      m.get("inputs", false);
      m.finish();
      return false;
    }
    spec_ = &it->second;
    s.model.type = *type;
    s.space.dim = static_cast<int>(spec_->state_names.size());
    s.space.names = spec_->state_names;
    s.space.is_angle = spec_->state_is_angle;
    if (const Json* p = m.get("params")) {
      ObjectReader pr(ctx_, *p, m.child("params"));
      if (pr.ok()) {
        for (const ParamSpec& ps : spec_->params) {
          const bool required = !ps.default_value;
          auto v = ps.must_be_positive ? pr.positive(ps.name, required) : pr.number(ps.name, required);
          if (v || ps.default_value) s.model.params[ps.name] = v ? *v : *ps.default_value;
        }
        pr.finish();
      }
    }
    if (const Json* in = m.get("inputs")) read_inputs(*in, m.child("inputs"), s);
    m.finish();
    return ctx_.error_count() == errors_before;
  }

  // Each item gives every input field as a number or as a range {"from", "to", "step"}
  // (inclusive); an item expands to the product of its fields, the last field varying fastest.
  void read_inputs(const Json& j, const std::string& ptr, Scenario& s) {
    if (!j.is_array()) {
      ctx_.error(ptr, "expected an array of input groups");
      return;
    }
    if (j.empty()) {
      ctx_.error(ptr, "the input set is empty");
      return;
    }
    std::vector<Input> inputs;
    for (std::size_t g = 0; g < j.size(); ++g) {
      const std::string gptr = json_pointer_child(ptr, g);
      ObjectReader item(ctx_, j[g], gptr);
      if (!item.ok()) continue;
      std::vector<std::vector<double>> values;
      bool ok = true;
      for (const InputFieldSpec& f : spec_->input_fields) {
        const Json* v = item.get(f.name);
        if (!v) {
          ok = false;
          continue;
        }
        auto list = read_values(*v, item.child(f.name));
        if (!list) {
          ok = false;
          continue;
        }
        for (double& x : *list) x *= f.to_si;
        values.push_back(std::move(*list));
      }
      item.finish();
      if (!ok) continue;
      std::size_t total = 1;
      for (const auto& v : values) total *= v.size();
      if (inputs.size() + total > kMaxInputs) {
        ctx_.error(gptr, "more than " + std::to_string(kMaxInputs) + " inputs");
        return;
      }
      for (std::size_t k = 0; k < total; ++k) {
        Input u{};
        std::size_t rest = k;
        for (std::size_t f = values.size(); f-- > 0;) {
          u[f] = values[f][rest % values[f].size()];
          rest /= values[f].size();
        }
        inputs.push_back(u);
      }
    }
    s.model.inputs = std::move(inputs);
  }

  std::optional<std::vector<double>> read_values(const Json& j, const std::string& ptr) {
    if (j.is_number()) {
      auto v = ctx_.number(j, ptr);
      if (!v) return std::nullopt;
      return std::vector<double>{*v};
    }
    if (!j.is_object()) {
      const char* found = j.is_array()     ? "an array"
                          : j.is_string()  ? "a string"
                          : j.is_boolean() ? "a boolean"
                                           : "null";
      ctx_.error(ptr, std::string("expected a number or a range {\"from\", \"to\", \"step\"}, ") +
                          "found " + found);
      return std::nullopt;
    }
    ObjectReader r(ctx_, j, ptr);
    if (!r.ok()) return std::nullopt;
    auto from = r.number("from");
    auto to = r.number("to");
    auto step = r.positive("step");
    r.finish();
    if (!from || !to || !step) return std::nullopt;
    if (*to < *from) {
      ctx_.error(ptr, "range has to < from");
      return std::nullopt;
    }
    const double n = (*to - *from) / *step;
    const double rounded = std::round(n);
    if (std::fabs(n - rounded) > 1e-9 * std::fmax(1.0, n)) {
      ctx_.error(ptr, "range from " + num(*from) + " to " + num(*to) + " is not a whole number of steps of " + num(*step));
      return std::nullopt;
    }
    if (rounded + 1 > kMaxInputs) {
      ctx_.error(ptr, "range has more than " + std::to_string(kMaxInputs) + " values");
      return std::nullopt;
    }
    std::vector<double> out;
    for (int k = 0; k <= static_cast<int>(rounded); ++k) out.push_back(*from + k * *step);
    return out;
  }

  void read_state_bounds(ObjectReader& top, Scenario& s) {
    const Json* j = top.get("state_bounds");
    if (!j) return;
    ObjectReader r(ctx_, *j, top.child("state_bounds"));
    if (!r.ok()) return;
    for (int i = 0; i < s.space.dim; ++i) {
      const std::string& name = s.space.names[i];
      const Json* b = r.get(name);
      if (!b) continue;
      const std::string ptr = r.child(name);
      if (!b->is_array() || b->size() != 2) {
        ctx_.error(ptr, "expected [lower, upper]");
        continue;
      }
      auto lo = ctx_.number((*b)[0], json_pointer_child(ptr, 0));
      auto hi = ctx_.number((*b)[1], json_pointer_child(ptr, 1));
      if (!lo || !hi) continue;
      if (!(*lo < *hi)) {
        ctx_.error(ptr, "lower bound " + num(*lo) + " must be < upper bound " + num(*hi));
        continue;
      }
      if (s.space.is_angle[i] && (*lo < -std::numbers::pi - 1e-12 || *hi > std::numbers::pi + 1e-12)) {
        ctx_.error(ptr, "angle bounds must lie within [-pi, pi]");
        continue;
      }
      s.space.lower[i] = *lo;
      s.space.upper[i] = *hi;
    }
    r.finish();
  }

  void read_metric(ObjectReader& top, Scenario& s) {
    const Json* j = top.get("metric");
    if (!j) return;
    ObjectReader r(ctx_, *j, top.child("metric"));
    if (!r.ok()) return;
    // Without a known type the other members' names are unknown: report only the type.
    auto type = r.string("type");
    if (!type) return;
    const auto metrics = builtin_metrics();
    const auto it = metrics.find(*type);
    if (it == metrics.end()) {
      std::string known;
      for (const auto& [name, spec] : metrics) known += (known.empty() ? "" : ", ") + name;
      ctx_.error(r.child("type"), "unknown metric \"" + *type + "\" (known: " + known + ")");
      return;
    }
    s.metric_type = *type;
    for (const std::string& p : it->second.params)
      if (auto v = r.number_in(p, 0.0, 1e12)) s.metric_params[p] = *v;
    try {
      if (s.metric_params.size() == it->second.params.size()) {
        // The metric is largest between the bounds' corners; if it is finite there it is
        // finite for every pair of states the planner can compare.
        const Metric m = it->second.build(s.metric_params, s.space);
        const double widest = m(s.space.lower, s.space.upper);
        if (!std::isfinite(widest) || !std::isfinite(m.position_scale))
          ctx_.error(top.child("state_bounds"),
                     "bounds so wide that the " + *type +
                         " metric overflows between their corners; it must be finite for every pair of states");
      }
    } catch (const std::invalid_argument& e) {
      ctx_.error(r.child("type"), e.what());
    }
    r.finish();
  }

  void read_planner(ObjectReader& top, Scenario& s) {
    const Json* j = top.get("planner");
    if (!j) return;
    ObjectReader r(ctx_, *j, top.child("planner"));
    if (!r.ok()) return;
    if (auto v = r.positive("step_s")) s.model.step.step_s = *v;
    if (auto v = r.integer("substeps", 1, 100000)) s.model.step.substeps = static_cast<int>(*v);
    if (auto v = r.string("integrator")) {
      if (*v == "rk4") {
        s.model.step.integrator = Integrator::kRk4;
      } else if (*v == "exact" && spec_->has_closed_form) {
        s.model.step.integrator = Integrator::kExact;
      } else {
        ctx_.error(r.child("integrator"), "unknown integrator \"" + *v + "\" for model " +
                                              s.model.type + " (known: rk4" +
                                              (spec_->has_closed_form ? ", exact)" : ")"));
      }
    }
    if (auto v = r.integer("max_iterations", 1, kMaxIterations))
      s.planner.max_iterations = static_cast<int>(*v);
    if (auto v = r.positive("time_limit_s", false)) s.planner.time_limit_s = *v;
    if (const Json* t = r.get("goal_tolerance")) {
      ObjectReader tr(ctx_, *t, r.child("goal_tolerance"));
      if (tr.ok()) {
        for (int i = 0; i < s.space.dim; ++i)
          if (auto v = tr.positive(s.space.names[i])) s.planner.goal_tolerance[i] = *v;
        tr.finish();
      }
    }
    if (auto v = r.number_in("goal_bias", 0.0, 1.0)) s.planner.goal_bias = *v;
    for (const auto& [name, spec] : builtin_planners()) {
      const Json* section = r.get(name, false);
      if (!section) continue;
      if (!spec.check_section) {
        ctx_.error(r.child(name), "planner " + name + " takes no parameters");
        continue;
      }
      const std::size_t errors = ctx_.error_count();
      spec.check_section(ctx_, *section, r.child(name), s.space);
      if (ctx_.error_count() == errors) s.planner.sections[name] = *section;
    }
    r.finish();
  }

  void read_query(ObjectReader& top, Scenario& s) {
    const Json* j = top.get("query");
    if (!j) return;
    ObjectReader r(ctx_, *j, top.child("query"));
    if (!r.ok()) return;
    if (auto v = read_state(r, "start", s.space.names)) s.start = *v;
    if (auto v = read_state(r, "goal", s.space.names)) s.goal = *v;
    r.finish();
  }

  void read_random_queries(ObjectReader& top, Scenario& s) {
    const Json* j = top.get("random_queries");
    if (!j) return;
    ObjectReader r(ctx_, *j, top.child("random_queries"));
    if (!r.ok()) return;
    if (auto v = r.integer("count", 1, 1000000)) s.random_queries.count = static_cast<int>(*v);
    if (auto v = r.integer("seed", 0, std::numeric_limits<long long>::max()))
      s.random_queries.seed = static_cast<std::uint64_t>(*v);
    if (auto v = r.string("distribution")) {
      if (*v == "uniform")
        s.random_queries.distribution = StartDistribution::kUniform;
      else if (*v == "gaussian")
        s.random_queries.distribution = StartDistribution::kGaussian;
      else
        ctx_.error(r.child("distribution"),
                   "unknown distribution \"" + *v + "\" (known: uniform, gaussian)");
    }
    if (const Json* sp = r.get("spread")) {
      ObjectReader sr(ctx_, *sp, r.child("spread"));
      if (sr.ok()) {
        for (int i = 0; i < s.space.dim; ++i)
          if (auto v = sr.number_in(s.space.names[i], 0.0, 1e6)) s.random_queries.spread[i] = *v;
        sr.finish();
      }
    }
    r.finish();
  }

  void read_collection(ObjectReader& top, Scenario& s) {
    const Json* j = top.get("collection");
    if (!j) return;
    ObjectReader r(ctx_, *j, top.child("collection"));
    if (!r.ok()) return;
    if (auto v = r.integer("construction_queries", 1, 100000))
      s.collection.construction_queries = static_cast<int>(*v);
    if (auto v = r.integer("tests", 1, 1000000)) s.collection.tests = static_cast<int>(*v);
    if (auto v = r.integer("seed", 0, std::numeric_limits<long long>::max()))
      s.collection.seed = static_cast<std::uint64_t>(*v);
    if (auto v = r.integer("bins", 1, 1000)) s.collection.bins = static_cast<int>(*v);
    if (auto v = r.integer("joint_bins", 1, 1000)) s.collection.joint_bins = static_cast<int>(*v);
    const long long runs = static_cast<long long>(s.collection.construction_queries) * s.collection.tests;
    if (runs > CollectionConfig::kMaxRuns)
      ctx_.error(top.child("collection"), "construction_queries x tests = " + std::to_string(runs) + " runs, more than " +
                                              std::to_string(CollectionConfig::kMaxRuns) + " (each is held in memory)");
    r.finish();
  }

  // Start and goal must be valid states: inside the state bounds, footprint inside the world
  // and clear of every obstacle.
  void check_queries(const Scenario& s) {
    const World world(s.world_bounds, s.obstacles, s.footprint);
    // Says which walls or obstacles a colliding pose hits.
    auto collisions = [&](const State& x) {
      std::string why;
      const Rect& b = s.world_bounds;
      constexpr double inf = std::numeric_limits<double>::infinity();
      const Rect unbounded{-inf, -inf, inf, inf};
      if (!World(b, {}, s.footprint).footprint_free(x[0], x[1], x[2]))
        why = "the footprint leaves the world bounds [" + num(b.min_x) + ", " + num(b.max_x) +
              "] x [" + num(b.min_y) + ", " + num(b.max_y) + "]";
      for (std::size_t k = 0; k < s.obstacles.size(); ++k) {
        const World one(unbounded, {s.obstacles[k]}, s.footprint);
        if (one.footprint_free(x[0], x[1], x[2])) continue;
        why += std::string(why.empty() ? "" : "; ") + "the footprint overlaps obstacle " +
               std::to_string(k);
        if (!s.obstacle_names[k].empty()) why += " (\"" + s.obstacle_names[k] + "\")";
      }
      return why;
    };
    auto check = [&](const State& x, const char* which) {
      const std::string ptr = std::string("/query/") + which;
      for (int i = 0; i < s.space.dim; ++i) {
        if (s.space.is_angle[i]) continue;
        if (!(x[i] >= s.space.lower[i] && x[i] <= s.space.upper[i]))
          ctx_.error(json_pointer_child(ptr, s.space.names[i]),
                     std::string(which) + " is outside the state bounds [" +
                         num(s.space.lower[i]) + ", " + num(s.space.upper[i]) + "]");
      }
      if (s.space.is_angle.size() > 2 && s.space.is_angle[2] &&
          !(x[2] >= -std::numbers::pi && x[2] <= std::numbers::pi))
        ctx_.error(json_pointer_child(ptr, s.space.names[2]),
                   std::string(which) + " heading must lie in [-pi, pi]");
      if (!world.footprint_free(x[0], x[1], x[2]))
        ctx_.error(ptr, std::string(which) + " is in collision: " + collisions(x));
    };
    check(s.start, "start");
    check(s.goal, "goal");
  }

  JsonContext ctx_;
  std::map<std::string, ModelSpec> models_;
  const ModelSpec* spec_ = nullptr;
};

}  // namespace

ScenarioLoad load_scenario_text(const std::string& text, const std::string& file) {
  ScenarioLoad out;
  auto root = parse_json(text, file, out.diagnostics);
  if (!root) return out;
  Loader loader(file, out.diagnostics);
  auto s = loader.load(*root);
  if (s && out.diagnostics.empty()) {
    s->content_hash = fnv1a64(text);
    out.scenario = std::move(s);
  }
  return out;
}

ScenarioLoad load_scenario_file(const std::string& path) {
  auto text = read_text_file(path);
  if (auto* e = std::get_if<TextFileError>(&text)) {
    ScenarioLoad out;
    out.diagnostics.push_back({path, "", e->message});
    return out;
  }
  return load_scenario_text(std::get<std::string>(text), path);
}

ScenarioSetup build_setup(const Scenario& s) {
  ScenarioSetup setup;
  setup.model = builtin_models().at(s.model.type).build(s.model);
  setup.world = std::make_unique<World>(s.world_bounds, s.obstacles, s.footprint);
  setup.metric = builtin_metrics().at(s.metric_type).build(s.metric_params, s.space);
  return setup;
}

Problem ScenarioSetup::problem(const Scenario& s, const std::optional<State>& start) const {
  Problem p;
  p.model = model.get();
  p.world = world.get();
  p.space = &s.space;
  p.metric = &metric;
  p.start = start.value_or(s.start);
  p.goal = s.goal;
  p.goal_tolerance = s.planner.goal_tolerance;
  p.max_iterations = s.planner.max_iterations;
  p.time_limit_s = s.planner.time_limit_s;
  p.step_s = s.model.step.step_s;
  return p;
}

std::vector<State> random_query_starts(const Scenario& s, const ScenarioSetup& setup) {
  return draw_starts(s, setup, s.random_queries.count, s.random_queries.seed);
}

std::vector<State> draw_starts(const Scenario& s, const ScenarioSetup& setup, int count,
                               std::uint64_t seed) {
  constexpr int kTriesPerStart = 10000;
  Rng rng(seed);
  const Problem p = setup.problem(s);
  std::vector<State> starts;
  for (int q = 0; q < count; ++q) {
    bool found = false;
    for (int attempt = 0; attempt < kTriesPerStart && !found; ++attempt) {
      State x = s.start;
      for (int i = 0; i < s.space.dim; ++i) {
        const double w = s.random_queries.spread[i];
        if (s.random_queries.distribution == StartDistribution::kUniform) {
          x[i] += rng.uniform(-w, w);
        } else {
          // Box-Muller; both draws are consumed so the stream does not depend on branches.
          const double u1 = 1.0 - rng.uniform01(), u2 = rng.uniform01();
          x[i] += w * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
        }
        if (s.space.is_angle[i]) x[i] = wrap_angle(x[i]);
      }
      if (state_valid(p, x)) {
        starts.push_back(x);
        found = true;
      }
    }
    if (!found)
      throw std::runtime_error(s.file + ": /random_queries: no valid start found in " +
                               std::to_string(kTriesPerStart) + " draws around the construction start");
  }
  return starts;
}

OrderedJson state_to_json(const StateSpace& space, const State& s) {
  OrderedJson j = OrderedJson::object();
  for (int i = 0; i < space.dim; ++i) j[space.names[i]] = s[i];
  return j;
}

}  // namespace rrtbench
