// rrtbench reproduce: an experiment plan end to end. Per task, Algorithm 1's collection (kept in
// DIR/distributions/ and reused on a rerun); then every (task, sampler, query, trial) on worker
// threads. Finished runs are appended to DIR/runs.journal.csv as they complete, so a run that
// is interrupted (Ctrl-C, kill) resumes where it stopped; the outputs (runs.csv and the tables)
// are written whole at the end, in a fixed order, so they do not depend on threads, shards or
// interruptions.
#include <unistd.h>

#include <box2d/b2_settings.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>

#include "core/record.h"
#include "core/seeding.h"
#include "runner/args.h"
#include "runner/atomic_file.h"
#include "runner/collection.h"
#include "runner/commands.h"
#include "runner/experiment_plan.h"
#include "runner/parallel.h"
#include "runner/progress.h"
#include "runner/provenance.h"
#include "runner/runs_csv.h"
#include "runner/tables.h"

namespace rrtbench::cli {
namespace {

namespace fs = std::filesystem;

struct RunKey {
  int task_index, sampler_index, query, trial;
};

std::string key_of(const std::string& task, const std::string& sampler, int query, int trial) {
  return task + "/" + sampler + "/" + std::to_string(query) + "/" + std::to_string(trial);
}

std::vector<int> parse_task_list(const std::string& text) {
  std::vector<int> out;
  for (double v : parse_double_list(text, "--tasks")) {
    if (v != static_cast<int>(v) || v < 1) throw UsageError("--tasks: expected task numbers like 1,3");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

}  // namespace

int reproduce_command(const std::vector<std::string>& argv) {
  const auto wall_start = std::chrono::steady_clock::now();
  const Args args(argv, {"plan", "tasks", "trials", "jobs", "seed", "out", "shard", "max-runs", "paper"});
  no_positional(args);
  ExperimentPlan plan;
  try {
    plan = load_experiment_plan(args.get("plan").value_or("scenarios/experiments/paper.json"));
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  if (auto t = args.get("tasks")) {
    const std::vector<int> wanted = parse_task_list(*t);
    std::vector<PlanTask> kept;
    for (int w : wanted) {
      bool found = false;
      for (PlanTask& pt : plan.tasks)
        if (pt.task == w) {
          kept.push_back(std::move(pt));
          found = true;
        }
      if (!found) throw UsageError("--tasks: task " + std::to_string(w) + " is not in the plan " + plan.file);
    }
    plan.tasks = std::move(kept);
  }
  if (auto t = args.get("trials")) plan.trials = static_cast<int>(parse_integer(*t, "--trials", 1, 1'000'000));
  if (auto s = args.get("seed"))
    plan.base_seed = static_cast<std::uint64_t>(parse_integer(*s, "--seed", 0, std::numeric_limits<long long>::max()));
  const int jobs = static_cast<int>(parse_integer(args.get("jobs").value_or(std::to_string(default_jobs())), "--jobs", 1, 1024));
  int shard = 1, shards = 1;
  if (auto s = args.get("shard")) {
    const auto slash = s->find('/');
    if (slash == std::string::npos) throw UsageError("--shard: expected K/N, e.g. 2/4");
    shard = static_cast<int>(parse_integer(s->substr(0, slash), "--shard", 1, 1'000'000));
    shards = static_cast<int>(parse_integer(s->substr(slash + 1), "--shard", 1, 1'000'000));
    if (shard > shards) throw UsageError("--shard: K must be in [1, N]");
  }
  const long long max_runs =
      parse_integer(args.get("max-runs").value_or("-1"), "--max-runs", -1, std::numeric_limits<int>::max());
  const std::string paper_dir = args.get("paper").value_or("results/paper");
  const fs::path out = args.get("out").value_or("results/latest");
  fs::create_directories(out / "distributions");

  // What this directory is a run of: a rerun resumes only the same configuration.
  OrderedJson config;
  config["plan"] = plan.file;
  config["plan_hash"] = hash_hex(plan.content_hash);
  config["base_seed"] = plan.base_seed;
  config["trials"] = plan.trials;
  config["draw"] = draw_method_name(plan.draw);
  config["shard"] = std::to_string(shard) + "/" + std::to_string(shards);
  for (const PlanTask& t : plan.tasks) {
    OrderedJson jt;
    jt["task"] = t.task;
    jt["scenario"] = t.scenario_file;
    jt["scenario_hash"] = hash_hex(t.scenario.content_hash);
    jt["queries"] = t.queries;
    jt["samplers"] = t.samplers;
    config["tasks"].push_back(jt);
  }
  const fs::path config_file = out / "run_config.json";
  const fs::path journal_file = out / "runs.journal.csv";
  const fs::path runs_file = out / "runs.csv";
  std::string previous;
  {
    std::ifstream in(config_file);
    previous.assign(std::istreambuf_iterator<char>(in), {});
  }
  const bool same_config = previous == config.dump(2) + "\n";
  if (!same_config) {
    if (fs::exists(journal_file))
      throw UsageError(out.string() + " holds an unfinished run of another configuration (" + config_file.string() +
                       "); rerun that command to finish it, or use another --out");
    if (fs::exists(runs_file))
      std::fprintf(stderr, "replacing the results of another configuration in %s\n", out.c_str());
    // Distributions of another configuration may be for other scenario contents.
    for (const auto& e : fs::directory_iterator(out / "distributions"))
      if (e.path().extension() == ".json") fs::remove(e.path());
  }
  write_file_atomically(config_file.string(), config.dump(2) + "\n");

  // Per task: its set-up, its random-query starts (the same for every sampler) and, when a
  // learned sampler is planned, its distribution.
  struct TaskState {
    ScenarioSetup setup;
    std::vector<State> starts;
    std::optional<Distribution> distribution;
    std::string distribution_file;
  };
  std::vector<TaskState> tasks(plan.tasks.size());
  std::vector<std::string> distribution_files;
  for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
    const PlanTask& pt = plan.tasks[i];
    TaskState& ts = tasks[i];
    ts.setup = build_setup(pt.scenario);
    ts.starts = draw_starts(pt.scenario, ts.setup, pt.queries, pt.scenario.random_queries.seed);
    bool learned = false;
    for (const auto& s : pt.samplers) learned = learned || s.rfind("custom", 0) == 0;
    if (!learned) continue;
    ts.distribution_file = (out / "distributions" / (pt.scenario.name + ".json")).string();
    if (fs::exists(ts.distribution_file)) {
      ts.distribution = load_distribution_file(ts.distribution_file, pt.scenario);
    } else {
      std::fprintf(stderr, "collecting %s (Algorithm 1)\n", pt.scenario.name.c_str());
      CollectionOutcome c = run_collection(pt.scenario, plan.base_seed, jobs);
      write_file_atomically(ts.distribution_file, distribution_to_json(c.distribution, c.info).dump() + "\n");
      ts.distribution = std::move(c.distribution);
    }
    distribution_files.push_back(ts.distribution_file);
  }

  // Every run of the plan, in a fixed order; a shard takes every N-th.
  std::vector<RunKey> all;
  for (int t = 0; t < static_cast<int>(plan.tasks.size()); ++t)
    for (int s = 0; s < static_cast<int>(plan.tasks[t].samplers.size()); ++s)
      for (int q = 0; q < plan.tasks[t].queries; ++q)
        for (int k = 0; k < plan.trials; ++k) all.push_back({t, s, q, k});
  std::vector<RunKey> mine;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (static_cast<int>(i % shards) == shard - 1) mine.push_back(all[i]);
  auto name_of = [&](const RunKey& k) { return plan.tasks[k.task_index].scenario.name; };
  auto sampler_of = [&](const RunKey& k) { return plan.tasks[k.task_index].samplers[k.sampler_index]; };
  auto seed_of = [&](const RunKey& k) { return run_seed(plan.base_seed, name_of(k), sampler_of(k), k.query, k.trial); };

  // Resume: runs already in runs.csv (a finished run of the same configuration) and the
  // complete lines of the journal (a kill can cut the last one short) are not redone.
  std::map<std::string, RunRow> done;
  {
    std::set<std::string> wanted;
    for (const RunKey& k : mine) wanted.insert(key_of(name_of(k), sampler_of(k), k.query, k.trial));
    if (same_config && fs::exists(runs_file))
      for (const RunRow& row : read_runs_csv(runs_file.string())) {
        const std::string key = key_of(row.task, row.sampler, row.query, row.trial);
        if (!wanted.count(key)) throw UsageError(runs_file.string() + ": run " + key + " is not in this plan");
        done[key] = row;
      }
    std::ifstream in(journal_file, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    std::size_t begin = 0;
    for (std::size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1) {
      RunRow row = parse_csv_line(text.substr(begin, end - begin), journal_file.string());
      const std::string key = key_of(row.task, row.sampler, row.query, row.trial);
      if (!wanted.count(key)) throw UsageError(journal_file.string() + ": run " + key + " is not in this plan");
      done[key] = row;
    }
    if (begin != text.size()) {  // drop a cut-off last line before appending after it
      std::ofstream(journal_file, std::ios::binary | std::ios::trunc) << text.substr(0, begin);
    }
  }
  std::vector<RunKey> pending;
  for (const RunKey& k : mine)
    if (!done.count(key_of(name_of(k), sampler_of(k), k.query, k.trial))) pending.push_back(k);
  const bool limited = max_runs >= 0 && static_cast<long long>(pending.size()) > max_runs;
  if (limited) pending.resize(static_cast<std::size_t>(max_runs));

  // Samplers are built per worker and (task, sampler); their contexts live here.
  std::vector<std::vector<SamplerContext>> contexts(plan.tasks.size());
  const auto registry = builtin_samplers();
  for (std::size_t t = 0; t < plan.tasks.size(); ++t)
    for (const auto& s : plan.tasks[t].samplers) {
      const Scenario& sc = plan.tasks[t].scenario;
      SamplerContext c{&sc.space, sc.goal, sc.planner.goal_bias};
      if (s.rfind("custom", 0) == 0) {
        c.distribution = &*tasks[t].distribution;
        c.draw = plan.draw;
      }
      (void)registry.at(s).build(c);  // fails here, before any run, if it cannot be built
      contexts[t].push_back(c);
    }

  std::FILE* journal = std::fopen(journal_file.c_str(), "ab");
  if (!journal) throw std::runtime_error(journal_file.string() + ": cannot open for appending");
  std::mutex journal_mutex;
  Progress progress(static_cast<int>(mine.size()), static_cast<int>(done.size()));
  struct Worker {
    std::map<std::pair<int, int>, std::pair<std::unique_ptr<Rrt>, std::unique_ptr<Sampler>>> planners;
  };
  std::vector<Worker> workers(static_cast<std::size_t>(jobs));
  std::vector<RunRow> fresh(pending.size());
  parallel_for(static_cast<int>(pending.size()), jobs, [&](int i, int w) {
    const RunKey& k = pending[i];
    const PlanTask& pt = plan.tasks[k.task_index];
    auto& slot = workers[w].planners[{k.task_index, k.sampler_index}];
    if (!slot.first) {
      slot.first = std::make_unique<Rrt>(tasks[k.task_index].setup.problem(pt.scenario));
      slot.second = registry.at(sampler_of(k)).build(contexts[k.task_index][k.sampler_index]);
    }
    const State& start = tasks[k.task_index].starts[k.query];
    slot.first->set_start(start);
    const std::uint64_t seed = seed_of(k);
    Rng rng(seed);
    const PlanResult r = slot.first->plan(*slot.second, rng);
    fresh[i] = make_run_row(pt.scenario.name, sampler_of(k), k.query, k.trial, seed, pt.scenario.space.dim, start, r);
    const std::string line = to_csv_line(fresh[i]);
    std::lock_guard<std::mutex> lock(journal_mutex);
    std::fputs(line.c_str(), journal);
    std::fflush(journal);
    progress.tick();
  });
  std::fclose(journal);
  if (limited) {
    std::fprintf(stderr, "stopped after --max-runs %lld: %zu of %zu runs done; run the same command again to resume\n",
                 max_runs, done.size() + pending.size(), mine.size());
    return 3;
  }

  std::vector<RunRow> rows;
  for (auto& [key, row] : done) rows.push_back(row);
  rows.insert(rows.end(), fresh.begin(), fresh.end());
  std::sort(rows.begin(), rows.end(), run_order);
  std::string csv = runs_csv_header();
  for (const RunRow& r : rows) csv += to_csv_line(r);
  write_file_atomically(runs_file.string(), csv);
  write_tables(rows, paper_dir, distribution_files, out.string());

  double run_seconds = 0.0;
  for (const RunRow& r : rows) run_seconds += r.time_s;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  OrderedJson manifest;
  manifest["rrtbench"] = "reproduce";
  manifest["git_commit"] = git_commit();
  manifest["git_dirty"] = git_dirty();
  manifest["config"] = config;
  manifest["machine"] = machine_json();
  manifest["jobs"] = jobs;
  manifest["dependencies"] = {{"box2d", std::to_string(b2_version.major) + "." + std::to_string(b2_version.minor) + "." +
                                            std::to_string(b2_version.revision)},
                              {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                                                    std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                                    std::to_string(NLOHMANN_JSON_VERSION_PATCH)},
                              {"compiler", __VERSION__}};
  // Wall time adds up over the invocations that made these results (a resumed run has several;
  // a rerun of a finished one adds only its own few milliseconds).
  double earlier_wall = 0.0;
  if (same_config) {
    std::ifstream in(out / "manifest.json");
    const Json previous_manifest = Json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (previous_manifest.is_object() && previous_manifest.contains("wall_time_s") &&
        previous_manifest["wall_time_s"].is_number())
      earlier_wall = previous_manifest["wall_time_s"].get<double>();
  }
  const double total_wall = earlier_wall + wall;
  manifest["runs"] = rows.size();
  manifest["runs_this_invocation"] = pending.size();
  manifest["wall_time_s"] = total_wall;
  manifest["wall_time_this_invocation_s"] = wall;
  manifest["runs_per_s"] = total_wall > 0 ? static_cast<double>(rows.size()) / total_wall : 0.0;
  manifest["planner_time_s"] = run_seconds;
  write_file_atomically((out / "manifest.json").string(), manifest.dump(2) + "\n");
  fs::remove(journal_file);
  std::fprintf(stderr, "%zu runs in %.1f s (%.1f runs/s) -> %s\n", pending.size(), wall,
               wall > 0 ? pending.size() / wall : 0.0, out.c_str());
  return 0;
}

}  // namespace rrtbench::cli
