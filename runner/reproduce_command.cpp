// rrtbench reproduce: an experiment plan end to end. Per task, Algorithm 1's collection (kept in
// DIR/distributions/ and reused on a rerun) and every run of the plan (runner/experiment.h), on
// one pool of worker threads. Finished runs are appended to DIR/runs.journal.csv as they complete, so a run
// that is interrupted (Ctrl-C, kill) resumes where it stopped; the outputs (runs.csv and the
// tables) are written whole at the end, in a fixed order, so they do not depend on threads,
// shards or interruptions.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/distribution_file.h"
#include "core/json_reader.h"
#include "core/planning/planner_registry.h"
#include "core/samplers/sampler_registry.h"
#include "core/text_file.h"
#include "runner/args.h"
#include "runner/atomic_file.h"
#include "runner/collection.h"
#include "runner/commands.h"
#include "runner/dir_lock.h"
#include "runner/experiment.h"
#include "runner/journal.h"
#include "runner/manifest.h"
#include "runner/ompl_log.h"
#include "runner/parallel.h"
#include "runner/progress.h"
#include "runner/run_outputs.h"
#include "runner/tables.h"

namespace rrtbench::cli {
namespace {

namespace fs = std::filesystem;

struct Options {
  ExperimentPlan plan;
  int jobs = 1;
  int shard = 1, shards = 1;
  long long max_runs = -1;
  std::string paper_dir;
  fs::path out;
};

std::vector<int> parse_task_list(const std::string& text) {
  std::vector<int> out;
  for (std::size_t begin = 0; begin <= text.size();) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const int task = static_cast<int>(parse_integer(text.substr(begin, comma - begin), "--tasks", 1, 1000));
    if (std::find(out.begin(), out.end(), task) != out.end())
      throw UsageError("--tasks: task " + std::to_string(task) + " is listed twice");
    out.push_back(task);
    begin = comma + 1;
  }
  return out;
}

Options parse_options(const std::vector<std::string>& argv) {
  const Args args(argv, {"plan", "tasks", "trials", "jobs", "seed", "out", "shard", "max-runs", "paper", "time-limit"});
  no_positional(args);
  Options o;
  try {
    o.plan = load_experiment_plan(args.get("plan").value_or("scenarios/experiments/paper.json"));
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  if (auto t = args.get("tasks")) {
    std::vector<PlanTask> kept;
    for (int w : parse_task_list(*t)) {
      bool found = false;
      for (PlanTask& pt : o.plan.tasks)
        if (pt.task == w) {
          kept.push_back(std::move(pt));
          found = true;
        }
      if (!found) throw UsageError("--tasks: task " + std::to_string(w) + " is not in the plan " + o.plan.file);
    }
    o.plan.tasks = std::move(kept);
  }
  if (auto t = args.get("trials")) {  // every task's, its own trials included
    o.plan.trials = static_cast<int>(parse_integer(*t, "--trials", 1, 1'000'000));
    for (PlanTask& pt : o.plan.tasks) pt.trials.reset();
  }
  if (auto t = args.get("time-limit")) {  // every variant's (the collections ignore it: runner/collection.cpp)
    const double limit = parse_time_limit(*t);
    for (PlanTask& pt : o.plan.tasks)
      for (PlanVariant& v : pt.variants) v.scenario.planner.time_limit_s = limit;
  }
  if (auto s = args.get("seed"))
    o.plan.base_seed = static_cast<std::uint64_t>(parse_integer(*s, "--seed", 0, std::numeric_limits<long long>::max()));
  o.jobs = static_cast<int>(parse_integer(args.get("jobs").value_or(std::to_string(default_jobs())), "--jobs", 1, 1024));
  if (auto s = args.get("shard")) {
    const auto slash = s->find('/');
    if (slash == std::string::npos) throw UsageError("--shard: expected K/N, e.g. 2/4");
    o.shard = static_cast<int>(parse_integer(s->substr(0, slash), "--shard", 1, 1'000'000));
    o.shards = static_cast<int>(parse_integer(s->substr(slash + 1), "--shard", 1, 1'000'000));
    if (o.shard > o.shards) throw UsageError("--shard: K must be in [1, N]");
  }
  o.max_runs = parse_integer(args.get("max-runs").value_or("-1"), "--max-runs", -1, std::numeric_limits<int>::max());
  o.paper_dir = args.get("paper").value_or("results/paper");
  o.out = args.get("out").value_or("results/latest");
  try {
    check_paper_files(o.paper_dir);
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("--paper: ") + e.what());
  }
  check_out_is_not_paper(o.out.string(), o.paper_dir);
  const long double runs = run_count(o.plan);
  if (runs > kMaxPlanRuns)
    throw std::runtime_error(o.plan.file + ": " + std::to_string(static_cast<double>(runs)) +
                             " runs, more than one reproduce holds (" + std::to_string(kMaxPlanRuns) +
                             "); use fewer trials or queries, or split the plan");
  return o;
}

// "TASK[/VARIANT]: S s" of the plan's first time-limited scenario, or "".
std::string first_time_limited(const ExperimentPlan& plan) {
  for (const PlanTask& t : plan.tasks)
    for (const PlanVariant& v : t.variants)
      if (std::isfinite(v.scenario.planner.time_limit_s)) {
        std::ostringstream text;
        text << t.base().scenario.name << (v.name == kBaseVariant ? "" : "/" + v.name) << ": "
             << v.scenario.planner.time_limit_s << " s";
        return text.str();
      }
  return "";
}

// Per (task, variant): its set-up, its random-query starts (the same for every planner and
// sampler), its samplers' inputs and, when a sampler needs one, its learned distribution: read
// from DIR/distributions/ (a variant's from DIR/distributions/VARIANT/), or collected by
// `collection` on the workers beside the runs that do not need it.
struct VariantState {
  const PlanTask* task = nullptr;
  const PlanVariant* variant = nullptr;
  ScenarioSetup setup;
  std::vector<State> starts;
  std::vector<SamplerInputs> inputs;  // per sampler of the task
  std::optional<Distribution> distribution;
  std::string distribution_file;
  std::unique_ptr<CollectionRuns> collection;  // while the distribution is being collected
};

// Every (task, variant) of the plan, tasks in order and each task's variants in order, and
// where each task's first is.
struct Units {
  std::vector<VariantState> all;
  std::vector<std::size_t> first;  // per task
  VariantState& of(const PlannedRun& r) { return all[first[static_cast<std::size_t>(r.task)] + static_cast<std::size_t>(r.variant)]; }
};

fs::path variant_dir(const fs::path& dir, const PlanVariant& v) { return v.is_base() ? dir : dir / v.name; }

// The inputs of the unit's samplers that need its distribution, once it is there; a sampler that
// cannot be built fails here, before any of its runs.
void attach_distribution(VariantState& u) {
  for (std::size_t s = 0; s < u.task->samplers.size(); ++s) {
    const SamplerSpec& spec = sampler_spec(u.task->samplers[s].component);
    if (!spec.needs_distribution) continue;
    u.inputs[s].distribution = &*u.distribution;
    (void)spec.make(u.inputs[s]);
  }
}

// The inputs of the unit's samplers; built once here so a sampler that cannot be built fails
// before any run (one that needs a distribution still being collected: as soon as it is there).
void make_sampler_inputs(VariantState& u) {
  const Scenario& sc = u.variant->scenario;
  for (const ComponentConfig& c : u.task->samplers) {
    const SamplerSpec& spec = sampler_spec(c.component);
    SamplerInputs in{&sc.space, sc.goal, sc.planner.goal_bias, nullptr, c.params};
    if (!spec.needs_distribution) (void)spec.make(in);
    u.inputs.push_back(std::move(in));
  }
  if (u.distribution) attach_distribution(u);
}

Units prepare_units(const Options& o, std::vector<std::string>* base_distribution_files) {
  Units units;
  std::size_t count = 0;
  for (const PlanTask& pt : o.plan.tasks) count += pt.variants.size();
  units.all.resize(count);  // never resized again: inputs point into the units
  std::size_t u = 0;
  for (const PlanTask& pt : o.plan.tasks) {
    units.first.push_back(u);
    for (const PlanVariant& pv : pt.variants) {
      VariantState& vs = units.all[u++];
      vs.task = &pt;
      vs.variant = &pv;
      const Scenario& sc = pv.scenario;
      // The scenario the variant's runs replay with (`rrtbench plan --scenario`).
      if (!pv.is_base()) {
        fs::create_directories(o.out / "variants" / pv.name);
        write_file_atomically((o.out / "variants" / pv.name / (sc.name + ".json")).string(), pv.text);
      }
      vs.setup = build_setup(sc);
      vs.starts = draw_starts(sc, vs.setup, pt.queries, sc.random_queries.seed);
      bool learned = false;
      for (const auto& s : pv.samplers) learned = learned || sampler_spec(s.component).needs_distribution;
      if (learned) {
        const fs::path dir = variant_dir(o.out / "distributions", pv);
        fs::create_directories(dir);
        vs.distribution_file = (dir / (sc.name + ".json")).string();
        if (fs::exists(vs.distribution_file)) {
          vs.distribution = load_distribution_file(vs.distribution_file, sc);
        } else {
          std::fprintf(stderr, "collecting %s%s (Algorithm 1)\n", sc.name.c_str(),
                       pv.is_base() ? "" : (" variant " + pv.name).c_str());
          vs.collection = std::make_unique<CollectionRuns>(sc, o.plan.base_seed, o.jobs, pv.name);
        }
        if (pv.is_base()) base_distribution_files->push_back(vs.distribution_file);
      }
      make_sampler_inputs(vs);
    }
  }
  return units;
}

// Why `out` cannot resume: its journal is of the configuration in `previous` (run_config.json's
// text), not of `now`; and what can be done about it.
std::string unfinished_run_message(const fs::path& out, const std::string& previous, const OrderedJson& now) {
  const std::string journal = (out / "runs.journal.csv").string();
  const std::string ways = "remove " + journal + " to start over (its finished runs are redone), or use another --out";
  Diagnostics problems;  // any: the recorded configuration cannot be compared
  const std::optional<Json> was = parse_json(previous, (out / "run_config.json").string(), problems);
  if (!was || !problems.empty())
    return out.string() + " holds an unfinished run whose run_config.json is missing or not JSON; " + ways;
  const Json is = Json::parse(now.dump());
  const std::vector<std::string> edited = edited_scenarios(*was, is);
  if (!edited.empty()) {
    std::string files;
    for (const std::string& f : edited) files += (files.empty() ? "" : ", ") + f;
    return out.string() + " holds an unfinished run of this plan begun before " + files +
           " changed (its scenario_hash in run_config.json differs), so rerunning cannot finish it: restore " +
           files + " as it was to finish it, or " + ways;
  }
  return out.string() + " holds an unfinished run of another configuration (run_config.json differs in " +
         run_config_difference(*was, is) + ", as recorded vs now); rerun that command to finish it, or " + ways;
}

// Refuses `out` when it holds outputs (runner/run_outputs.h), naming them.
void check_no_outputs(const fs::path& out) {
  const std::vector<fs::path> found = run_outputs(out.string());
  if (!found.empty())
    throw std::runtime_error(out.string() + " holds " + output_names(out.string(), found) +
                             " but no run_config.json: not a reproduce directory; use another --out or remove them");
}

}  // namespace

int reproduce_command(const std::vector<std::string>& argv) {
  const auto wall_start = std::chrono::steady_clock::now();
  const Options o = parse_options(argv);
  const ExperimentPlan& plan = o.plan;
  if (const std::string limited = first_time_limited(plan); !limited.empty())
    std::cerr << "reproduce: warning: runs are time-limited (" << limited
              << "): their results depend on this machine's speed and load\n";
  fs::create_directories(o.out);
  const DirLock lock(o.out.string());  // held to the end: one writer of the directory at a time

  const OrderedJson config = run_config_json(plan, o.shard, o.shards);
  const fs::path config_file = o.out / "run_config.json";
  const fs::path journal_file = o.out / "runs.journal.csv";
  const fs::path runs_file = o.out / "runs.csv";
  const std::string previous = fs::exists(config_file) ? read_text_file_or_throw(config_file.string()) : "";
  const bool same_config = previous == config.dump(2) + "\n";
  if (!same_config) {
    if (fs::exists(journal_file)) throw std::runtime_error(unfinished_run_message(o.out, previous, config));
    // Outputs are removed only as another configuration's, which its run_config.json says they
    // are; without one they may be anything (a paper's files, a draft's figures, a `table`
    // merge), and they are not ours to remove.
    if (!fs::exists(config_file)) check_no_outputs(o.out);
    // Another configuration's outputs go before its run_config.json is replaced, runs.csv first
    // (runner/run_outputs.h): a kill at any moment leaves them complete beside their own
    // configuration, or incomplete and unused, never beside the new one.
    if (remove_run_outputs(o.out.string()))
      std::fprintf(stderr, "removed the results of another configuration from %s\n", o.out.c_str());
    write_file_atomically(config_file.string(), config.dump(2) + "\n");
  }
  fs::create_directories(o.out / "distributions");
  // Distributions of the base variants only feed collection.csv (Table 1 is of the paper's scenarios).
  std::vector<std::string> distribution_files;
  Units units = prepare_units(o, &distribution_files);
  const std::vector<PlannedRun> mine = shard_of(expand_plan(plan), o.shard, o.shards);

  // Resume: runs already in runs.csv (a finished run of the same configuration) and the
  // complete lines of the journal are not redone.
  std::map<RunKey, RunRow> done;
  {
    std::set<RunKey> wanted;
    for (const PlannedRun& r : mine) wanted.insert(r.key);
    // Row i of runs.csv is on line i + 2 (after the header), of the journal on line i + 1.
    auto keep = [&](std::vector<RunRow> rows, const fs::path& from, int first_line) {
      for (std::size_t i = 0; i < rows.size(); ++i) {
        if (!wanted.count(rows[i].key))
          throw std::runtime_error(from.string() + ": line " + std::to_string(first_line + static_cast<int>(i)) +
                                   ": run " + rows[i].key.text() + " is not in this plan; remove " + from.string() +
                                   " to redo its runs, or use another --out");
        done[rows[i].key] = std::move(rows[i]);
      }
    };
    if (same_config && fs::exists(runs_file)) keep(read_runs_csv(runs_file.string()), runs_file, 2);
    keep(read_journal(journal_file.string()), journal_file, 1);
  }
  std::vector<PlannedRun> pending;
  for (const PlannedRun& r : mine)
    if (!done.count(r.key)) pending.push_back(r);
  const bool limited = o.max_runs >= 0 && static_cast<long long>(pending.size()) > o.max_runs;
  if (limited) pending.resize(static_cast<std::size_t>(o.max_runs));

  Journal journal(journal_file.string());
  Progress progress(static_cast<int>(mine.size()), static_cast<int>(done.size()));
  // One pool of workers takes the collection runs first, then the plan's runs in order. The
  // worker that finishes a task's last collection run builds and writes its distribution; a
  // run whose sampler needs it waits until then (by the time one is handed out, every
  // collection run has been, so the wait is at most the last ones' length).
  std::vector<std::pair<std::size_t, int>> collection_runs;  // (unit, run)
  std::vector<int> collection_left(units.all.size(), 0);
  for (std::size_t u = 0; u < units.all.size(); ++u)
    if (units.all[u].collection) {
      collection_left[u] = units.all[u].collection->runs();
      for (int k = 0; k < collection_left[u]; ++k) collection_runs.emplace_back(u, k);
    }
  std::mutex collected_mutex;
  std::condition_variable collected;
  std::exception_ptr collection_error;  // the first failed collection's, for every run waiting on one
  auto finish_collection = [&](VariantState& u) {
    try {
      CollectionOutcome c = u.collection->finish();
      write_file_atomically(u.distribution_file, distribution_to_json(c.distribution, c.info).dump() + "\n");
      const std::lock_guard<std::mutex> lock(collected_mutex);
      u.distribution = std::move(c.distribution);
      attach_distribution(u);
      u.collection.reset();  // its planners are no longer needed
    } catch (...) {
      const std::lock_guard<std::mutex> lock(collected_mutex);
      if (!collection_error) collection_error = std::current_exception();
      collected.notify_all();
      throw;
    }
    collected.notify_all();
  };
  auto wait_for_distribution = [&](const VariantState& u) {
    std::unique_lock<std::mutex> lock(collected_mutex);
    collected.wait(lock, [&] { return u.distribution.has_value() || collection_error; });
    if (!u.distribution) std::rethrow_exception(collection_error);
  };
  // Each worker keeps a planner and a sampler per (task, variant, planner, sampler), reused across runs.
  struct Slot {
    std::unique_ptr<Planner> planner;
    std::unique_ptr<Sampler> sampler;
  };
  std::vector<std::map<std::tuple<int, int, int, int>, Slot>> workers(static_cast<std::size_t>(o.jobs));
  std::vector<RunRow> fresh(pending.size());
  const int first_run = static_cast<int>(collection_runs.size());
  parallel_for(first_run + static_cast<int>(pending.size()), o.jobs, [&](int i, int w) {
    if (i < first_run) {
      const auto [u, k] = collection_runs[static_cast<std::size_t>(i)];
      units.all[u].collection->run(k, w);
      bool last;
      {
        const std::lock_guard<std::mutex> lock(collected_mutex);
        last = --collection_left[u] == 0;
      }
      if (last) finish_collection(units.all[u]);
      return;
    }
    i -= first_run;
    const PlannedRun& r = pending[i];
    VariantState& u = units.of(r);
    const Scenario& scenario = u.variant->scenario;
    const ComponentConfig& sampler = u.task->samplers[r.sampler];
    if (sampler_spec(sampler.component).needs_distribution) wait_for_distribution(u);
    Slot& slot = workers[w][{r.task, r.variant, r.planner, r.sampler}];
    const Problem problem = u.setup.problem(scenario);
    if (!slot.planner) {
      const ComponentConfig& planner = plan.planners[r.planner];
      const std::optional<Json> section = planner_section(planner, scenario);
      slot.planner = planner_spec(planner.component).build(problem, section ? &*section : nullptr);
      slot.sampler = sampler_spec(sampler.component).make(u.inputs[r.sampler]);
    }
    const State& start = u.starts[r.key.query];
    Rng rng(r.seed);
    PlanOutcome outcome;
    try {
      outcome = slot.planner->plan(start, *slot.sampler, rng);
    } catch (const std::exception& e) {
      throw std::runtime_error(r.key.text() + ": " + e.what());
    }
    fresh[i] = RunRow{r.key, r.seed, scenario.space.dim, start, compute_run_metrics(problem, slot.planner->tree(), outcome)};
    journal.append(fresh[i]);
    progress.tick();
  });
  if (limited) {
    std::fprintf(stderr, "stopped after --max-runs %lld: %zu of %zu runs done; run the same command again to resume\n",
                 o.max_runs, done.size() + pending.size(), mine.size());
    return 3;
  }

  std::vector<RunRow> rows;
  for (auto& [key, row] : done) rows.push_back(row);
  rows.insert(rows.end(), fresh.begin(), fresh.end());
  std::sort(rows.begin(), rows.end(), run_order);
  std::string csv = runs_csv_header();
  for (const RunRow& r : rows) csv += to_csv_line(r);
  write_file_atomically(runs_file.string(), csv);
  write_tables(rows, o.paper_dir, distribution_files, o.out.string());
  write_metrics_description(o.out.string());

  ManifestInputs m;
  m.config = config;
  m.jobs = o.jobs;
  m.runs = rows.size();
  m.runs_this_invocation = pending.size();
  for (const RunRow& r : rows) m.planner_time_s += r.metric("time_s");
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  write_manifest(o.out.string(), m, same_config);
  // The same runs as OMPL benchmark logs, for ompl_benchmark_statistics and Planner Arena.
  write_ompl_logs(rows, ompl_log_header(o.out), o.out / "ompl", true);
  fs::remove(journal_file);
  std::fprintf(stderr, "%zu runs in %.1f s (%.1f runs/s) -> %s\n", pending.size(), m.wall_s,
               m.wall_s > 0 ? pending.size() / m.wall_s : 0.0, o.out.c_str());
  return 0;
}

}  // namespace rrtbench::cli
