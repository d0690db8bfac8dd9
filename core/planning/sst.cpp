#include "core/planning/sst.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/planning/select_input.h"
#include "core/samplers/discrete_draw.h"
#include "core/samplers/sampler.h"

namespace rrtbench {
namespace {

void check_radius(double r, const char* name) {
  if (!(r > 0.0) || !std::isfinite(r))
    throw std::invalid_argument(std::string("sst: ") + name + " must be > 0 and finite, found " +
                                std::to_string(r));
}

}  // namespace

const char* sst_extension_name(SstExtension e) {
  return e == SstExtension::kSelectInput ? "select_input" : "random_input";
}

std::optional<SstExtension> parse_sst_extension(std::string_view name) {
  if (name == "select_input") return SstExtension::kSelectInput;
  if (name == "random_input") return SstExtension::kRandomInput;
  return std::nullopt;
}

Sst::Sst(const Problem& problem, const SstParams& params)
    : Planner(problem),
      params_(params),
      candidates_(problem.model->input_count()),
      witness_index_(*problem.metric, vertex_capacity(problem)) {
  check_radius(params.selection_radius, "selection_radius");
  check_radius(params.pruning_radius, "pruning_radius");
  if (problem.model->input_count() < 1) throw std::invalid_argument("sst: the model has no inputs");
  const auto n = static_cast<std::size_t>(vertex_capacity(problem));
  cost_.resize(n);
  children_.resize(n);
  witness_of_.resize(n);
  active_slot_.resize(n);
  active_.reserve(n);
  witness_point_.reserve(n);  // at most one new witness per iteration, plus the root's
  witness_rep_.reserve(n);
}

int Sst::best_near(const State& x_rand) const {
  const Metric& metric = *problem().metric;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int best = -1, nearest = -1;
  double best_cost = kInf, nearest_d = kInf;
  // active_ is unordered, so ties are settled on the id explicitly: the result is what a scan
  // over the active vertices in id order with strict '<' returns.
  for (const ActiveVertex& a : active_) {
    const double d = metric(a.state, x_rand);
    if (d <= params_.selection_radius &&
        (a.cost < best_cost || (a.cost == best_cost && a.id < best))) {
      best_cost = a.cost;
      best = a.id;
    }
    if (d < nearest_d || (d == nearest_d && a.id < nearest)) {
      nearest_d = d;
      nearest = a.id;
    }
  }
  // Only a query at no finite distance from any vertex (NaN or inf) leaves neither; the
  // caller would read tree.state[-1].
  if (best < 0 && nearest < 0)
    throw std::domain_error("SST best near: the metric is not finite between the query and any active vertex");
  return best >= 0 ? best : nearest;
}

bool Sst::extend(const State& x_sel, const State& x_rand, Rng& rng, State* x_new, int* input,
                 std::int64_t* checks) {
  const Problem& p = problem();
  if (params_.extension == SstExtension::kSelectInput) {
    *input = select_input(p, x_sel, x_rand, candidates_, x_new, checks);
    return *input >= 0;
  }
  *input = static_cast<int>(
      uniform_below(rng, static_cast<std::uint64_t>(p.model->input_count())));
  *x_new = p.model->propagate(x_sel, *input);
  ++*checks;
  return state_valid(p, *x_new);
}

void Sst::activate(int v) {
  active_slot_[v] = static_cast<int>(active_.size());
  active_.push_back({mutable_tree().state[v], cost_[v], v});  // within the reserved capacity
}

void Sst::deactivate(int v) {
  const int slot = active_slot_[v];
  active_[slot] = active_.back();
  active_slot_[active_[slot].id] = slot;
  active_.pop_back();
  active_slot_[v] = -1;
}

void Sst::prune(int v) {
  Tree& tree = mutable_tree();
  while (v != 0 && active_slot_[v] < 0 && children_[v] == 0) {
    tree.remove(v);
    v = tree.parent[v];
    --children_[v];
  }
}

PlanOutcome Sst::do_plan(const State& start, Sampler& sampler, Rng& rng) {
  const Problem& p = problem();
  const Metric& metric = *p.metric;
  Tree& tree = mutable_tree();
  active_.clear();
  witness_index_.clear();
  witness_point_.clear();
  witness_rep_.clear();

  tree.add(start, -1, -1, start);
  cost_[0] = 0.0;
  children_[0] = 0;
  witness_of_[0] = 0;
  activate(0);
  witness_index_.insert(start);
  witness_point_.push_back(start);
  witness_rep_.push_back(0);

  PlanOutcome r;
  r.goal_vertex = 0;
  r.goal_distance = metric(start, p.goal);
  if (within_tolerance(*p.space, start, p.goal, p.goal_tolerance)) {
    r.success = true;
    r.first_solution_iteration = 0;
    r.path = {0};
    r.first_path = r.path;
    return r;
  }

  int best = -1, first = -1;  // the best and the first solution's last vertex
  int nearest_goal = 0;       // without a solution: the added vertex nearest the goal
  double nearest_goal_d = r.goal_distance;
  int iterations = 0;
  for (int iteration = 1; iteration <= p.max_iterations; ++iteration) {
    if (out_of_time(iteration - 1)) {
      r.timed_out = true;
      break;
    }
    iterations = iteration;
    const State x_rand = sampler.sample(rng);
    const int sel = best_near(x_rand);
    State x_new;
    int input = -1;
    if (!extend(tree.state[sel], x_rand, rng, &x_new, &input, &r.collision_checks)) continue;
    const double c = cost_[sel] + metric(tree.state[sel], x_new);

    int w = witness_index_.nearest(x_new);
    if (metric(x_new, witness_point_[w]) > params_.pruning_radius) {
      w = witness_count();
      witness_index_.insert(x_new);
      witness_point_.push_back(x_new);  // within the reserved capacity
      witness_rep_.push_back(-1);
    }
    const int old_rep = witness_rep_[w];
    if (old_rep >= 0 && !(c < cost_[old_rep])) continue;

    const int v = tree.add(x_new, sel, input, x_rand);
    cost_[v] = c;
    children_[v] = 0;
    ++children_[sel];
    witness_of_[v] = w;
    witness_rep_[w] = v;
    activate(v);
    if (old_rep >= 0) {
      // old_rep is no ancestor of v: every ancestor costs at most cost(sel) <= c < its cost.
      deactivate(old_rep);
      prune(old_rep);
    }

    const double d = metric(x_new, p.goal);
    if (d < nearest_goal_d) {
      nearest_goal_d = d;
      nearest_goal = v;
    }
    if (within_tolerance(*p.space, x_new, p.goal, p.goal_tolerance) &&
        (best < 0 || c < cost_[best])) {
      best = v;
      if (first < 0) {
        first = v;
        r.first_solution_iteration = iteration;
      }
    }
  }

  r.iterations = iterations;
  r.success = best >= 0;
  r.goal_vertex = r.success ? best : nearest_goal;
  r.goal_distance = metric(tree.state[r.goal_vertex], p.goal);
  if (r.success) {
    // Parents never change and pruned vertices keep their data, so the paths read now are the
    // paths as they were when found.
    r.path = tree.path_to(best);
    r.first_path = tree.path_to(first);
  }
  return r;
}

std::optional<SstParams> read_sst_params(const JsonContext& ctx, const Json& j,
                                         const std::string& pointer) {
  const std::size_t errors = ctx.error_count();
  ObjectReader r(ctx, j, pointer);
  if (!r.ok()) return std::nullopt;
  SstParams params;
  if (auto v = r.positive("selection_radius")) params.selection_radius = *v;
  if (auto v = r.positive("pruning_radius")) params.pruning_radius = *v;
  if (auto v = r.string("extension", false)) {
    if (auto e = parse_sst_extension(*v))
      params.extension = *e;
    else
      ctx.error(r.child("extension"),
                "unknown extension \"" + *v + "\" (known: random_input, select_input)");
  }
  r.finish();
  if (ctx.error_count() != errors) return std::nullopt;
  return params;
}


}  // namespace rrtbench
