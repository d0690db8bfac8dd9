#include "runner/engine/engine.h"

#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>

#include "core/distribution_file.h"
#include "runner/atomic_file.h"
#include "runner/engine/collection.h"
#include "runner/engine/planners.h"
#include "runner/parallel.h"

namespace rrtbench::cli {
namespace {

std::string unit_name(const RunUnit& u) {
  return u.scenario->name + (u.variant == kBaseVariant ? "" : " variant " + u.variant);
}

}  // namespace

struct RunEngine::Impl {
  struct Unit {
    RunUnit spec;
    ScenarioSetup setup;
    Problem problem;
    std::vector<State> starts;
    std::vector<SamplerInputs> inputs;  // per sampler; a learned one's distribution once it is there
    std::unique_ptr<CollectionRuns> collection;  // while the distribution is being collected
    std::optional<CollectionSummary> collected;
  };
  struct Slot {
    std::unique_ptr<Planner> planner;
    std::unique_ptr<Sampler> sampler;
  };

  std::vector<Unit> units;
  int jobs = 1;
  std::mutex collected_mutex;
  std::condition_variable collected;
  std::exception_ptr collection_error;  // the first failed collection's, for every run waiting on one

  // A learned sampler that cannot be built from the distribution fails here, before its runs.
  void attach_distribution(Unit& u) {
    for (std::size_t s = 0; s < u.spec.samplers.size(); ++s) {
      if (!u.spec.samplers[s].spec->needs_distribution) continue;
      u.inputs[s].distribution = &*u.spec.distribution;
      (void)u.spec.samplers[s].spec->make(u.inputs[s]);
    }
  }

  void finish_collection(Unit& u) {
    try {
      CollectionOutcome c = u.collection->finish();
      write_file_atomically(u.spec.distribution_file, distribution_to_json(c.distribution, c.info).dump() + "\n");
      const std::lock_guard<std::mutex> lock(collected_mutex);
      u.spec.distribution = std::move(c.distribution);
      u.collected = CollectionSummary{c.runs, c.successes, c.shape};
      attach_distribution(u);
      u.collection.reset();  // its planners are no longer needed
    } catch (...) {
      const std::lock_guard<std::mutex> lock(collected_mutex);
      if (!collection_error) collection_error = std::current_exception();
      collected.notify_all();
      throw;
    }
    collected.notify_all();
  }

  void wait_for_distribution(const Unit& u) {
    std::unique_lock<std::mutex> lock(collected_mutex);
    collected.wait(lock, [&] { return u.spec.distribution.has_value() || collection_error; });
    if (!u.spec.distribution) std::rethrow_exception(collection_error);
  }

  void prepare(Unit& u) {
    const Scenario& sc = *u.spec.scenario;
    u.setup = build_setup(sc);
    u.problem = u.setup.problem(sc, u.spec.own_start);
    if (u.spec.own_start && !state_valid(u.problem, *u.spec.own_start))
      throw std::invalid_argument("its start is outside the state bounds or in collision");
    u.starts = draw_starts(sc, u.setup, u.spec.queries, sc.random_queries.seed);
    for (const SamplerSetup& s : u.spec.samplers) {
      SamplerInputs in{&sc.space, sc.goal, sc.planner.goal_bias, nullptr, s.params};
      if (!s.spec->needs_distribution) (void)s.spec->make(in);
      u.inputs.push_back(std::move(in));
    }
    if (u.spec.distribution) attach_distribution(u);
  }

  RunResult plan_one(const EngineRun& r, Slot& slot, const std::vector<RunSink*>& sinks, bool keep_detail) {
    Unit& u = units[r.unit];
    const Scenario& scenario = *u.spec.scenario;
    const PlannerSetup& planner = u.spec.planners[static_cast<std::size_t>(r.planner)];
    const SamplerSetup& sampler = u.spec.samplers[static_cast<std::size_t>(r.sampler)];
    if (sampler.spec->needs_distribution) wait_for_distribution(u);
    if (!slot.planner) {
      slot.planner = planner.spec->build(u.problem, planner.section ? &*planner.section : nullptr);
      slot.sampler = sampler.spec->make(u.inputs[static_cast<std::size_t>(r.sampler)]);
    }
    const State& start = r.key.query >= 0 ? u.starts.at(static_cast<std::size_t>(r.key.query)) : u.problem.start;
    Rng rng(r.seed);
    PlanOutcome outcome;
    try {
      outcome = slot.planner->plan(start, *slot.sampler, rng);
    } catch (const std::exception& e) {
      throw std::runtime_error(r.key.text() + ": " + e.what());
    }
    auto d = std::make_shared<RunDetail>();
    d->planner_component = planner.spec->name;
    d->implementation = planner.spec->implementation;
    d->sampling = planner.spec->sampling;
    d->success_rule = planner.section ? planner.section->value("success_rule", planner.spec->success_rule)
                                      : planner.spec->success_rule;
    d->scenario_hash = scenario.content_hash;
    d->sampler_component = sampler.spec->name;
    d->distribution = sampler.spec->needs_distribution ? u.spec.distribution_file : "";
    d->sampler_params = sampler.params;
    d->sampler_counters = slot.sampler->counters();
    d->goal = u.problem.goal;
    d->time_limit_s = u.problem.time_limit_s;
    d->outcome = std::move(outcome);
    RunResult result{r.key, r.seed, scenario.space.dim, start,
                     compute_run_metrics(u.problem, slot.planner->tree(), d->outcome), d};
    const RunView view{scenario, u.setup, u.problem, slot.planner->tree()};
    for (RunSink* sink : sinks) sink->on_run(result, view);
    // The sinks have seen the paths; what a command keeps is held to its end, so it keeps none.
    if (keep_detail) {
      std::vector<int>().swap(d->outcome.path);
      std::vector<int>().swap(d->outcome.first_path);
    } else {
      result.detail.reset();
    }
    return result;
  }

  // A unit's collection run; the one that finishes the last builds the distribution. A failed
  // run fails the collection: the runs waiting for its distribution are told, not left waiting.
  void collect_one(std::size_t unit, int run, int worker, std::vector<int>& left) {
    Unit& u = units[unit];
    try {
      u.collection->run(run, worker);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(collected_mutex);
      if (!collection_error) collection_error = std::current_exception();
      collected.notify_all();
      throw;
    }
    bool last;
    {
      const std::lock_guard<std::mutex> lock(collected_mutex);
      last = --left[unit] == 0;
    }
    if (last) finish_collection(u);
  }
};

RunEngine::RunEngine(std::vector<RunUnit> units, int jobs) : impl_(new Impl) {
  impl_->jobs = jobs;
  impl_->units.resize(units.size());  // never resized again: the inputs point into the units
  for (std::size_t i = 0; i < units.size(); ++i) {
    Impl::Unit& u = impl_->units[i];
    u.spec = std::move(units[i]);
    try {
      impl_->prepare(u);
    } catch (const std::exception& e) {
      throw std::runtime_error(unit_name(u.spec) + ": " + e.what());
    }
  }
}

RunEngine::~RunEngine() = default;

const RunUnit& RunEngine::unit(std::size_t u) const { return impl_->units.at(u).spec; }

const std::optional<CollectionSummary>& RunEngine::collected(std::size_t u) const { return impl_->units.at(u).collected; }

std::vector<RunResult> RunEngine::run(const std::vector<EngineRun>& runs, const std::vector<RunSink*>& sinks,
                                      bool keep_detail) {
  Impl& m = *impl_;
  for (const EngineRun& r : runs) {
    const RunUnit& u = m.units.at(r.unit).spec;
    if (u.samplers.at(static_cast<std::size_t>(r.sampler)).spec->needs_distribution && !u.distribution && !u.collect)
      throw std::runtime_error(unit_name(u) + ": sampler " + r.key.sampler + " needs a learned distribution and has none");
    // A run keyed by a sampler its planner does not draw from would misname what was drawn.
    const PlannerSetup& planner = u.planners.at(static_cast<std::size_t>(r.planner));
    if (!planner_runs_sampler(*planner.spec, *u.samplers.at(static_cast<std::size_t>(r.sampler)).spec))
      throw std::runtime_error(unit_name(u) + ": planner " + planner.name + " draws x_rand with " +
                               planner.spec->implementation + "'s own uniform sampler; run it with sampler uniform, "
                               "or use a planner that draws from the run's sampler");
  }
  // The collections first, then the runs in order. The worker that finishes a unit's last
  // collection run builds and writes its distribution; a run whose sampler needs it waits until
  // then (by the time one is handed out, every collection run has been, so the wait is at most
  // the last ones' length).
  std::vector<std::pair<std::size_t, int>> collection_runs;  // (unit, run)
  std::vector<int> collection_left(m.units.size(), 0);
  for (std::size_t u = 0; u < m.units.size(); ++u) {
    Impl::Unit& unit = m.units[u];
    if (!unit.spec.collect || unit.spec.distribution) continue;
    unit.collection = std::make_unique<CollectionRuns>(*unit.spec.scenario, unit.spec.collection_seed, m.jobs,
                                                       unit.spec.variant);
    collection_left[u] = unit.collection->runs();
    for (int k = 0; k < collection_left[u]; ++k) collection_runs.emplace_back(u, k);
  }
  // Each worker keeps a planner and a sampler per (unit, planner, sampler), reused across runs.
  std::vector<std::map<std::tuple<std::size_t, int, int>, Impl::Slot>> workers(static_cast<std::size_t>(m.jobs));
  std::vector<RunResult> results(runs.size());
  const int first_run = static_cast<int>(collection_runs.size());
  parallel_for(first_run + static_cast<int>(runs.size()), m.jobs, [&](int i, int w) {
    if (i < first_run) {
      const auto [u, k] = collection_runs[static_cast<std::size_t>(i)];
      m.collect_one(u, k, w, collection_left);
      return;
    }
    const EngineRun& r = runs[static_cast<std::size_t>(i - first_run)];
    Impl::Slot& slot = workers[static_cast<std::size_t>(w)][{r.unit, r.planner, r.sampler}];
    results[static_cast<std::size_t>(i - first_run)] = m.plan_one(r, slot, sinks, keep_detail);
  });
  return results;
}

}  // namespace rrtbench::cli
