#include "runner/engine/experiment_run.h"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <map>
#include <set>

#include "core/distribution_file.h"
#include "core/json_reader.h"
#include "core/text_file.h"
#include "runner/atomic_file.h"
#include "runner/dir_lock.h"
#include "runner/engine/engine.h"
#include "runner/engine/planners.h"
#include "runner/engine/sinks.h"
#include "runner/experiment.h"
#include "runner/manifest.h"
#include "runner/run_outputs.h"
#include "runner/tables.h"

namespace rrtbench::cli {
namespace {

namespace fs = std::filesystem;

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

// Makes `out` the directory of `config`: returns whether it already was (a resume). Another
// configuration's outputs are removed only as that configuration's, which its run_config.json
// says they are; without one they may be anything (a paper's files, a draft's figures, a `table`
// merge), and they are not ours to remove. They go before its run_config.json is replaced,
// runs.csv first (runner/run_outputs.h): a kill at any moment leaves them complete beside their
// own configuration, or incomplete and unused, never beside the new one.
bool claim_directory(const fs::path& out, const OrderedJson& config) {
  const fs::path config_file = out / "run_config.json";
  const std::string previous = fs::exists(config_file) ? read_text_file_or_throw(config_file.string()) : "";
  if (previous == config.dump(2) + "\n") return true;
  if (fs::exists(out / "runs.journal.csv")) throw std::runtime_error(unfinished_run_message(out, previous, config));
  if (!fs::exists(config_file)) {
    const std::vector<fs::path> found = run_outputs(out.string());
    if (!found.empty())
      throw std::runtime_error(out.string() + " holds " + output_names(out.string(), found) +
                               " but no run_config.json: not a reproduce directory; use another --out or remove them");
  }
  if (remove_run_outputs(out.string()))
    std::fprintf(stderr, "removed the results of another configuration from %s\n", out.c_str());
  write_file_atomically(config_file.string(), config.dump(2) + "\n");
  return false;
}

// One unit per (task, variant), tasks in plan order and each task's variants in order; `first`
// gets where each task's first is, `base_distributions` the base variants' distribution files
// (they feed collection.csv: Table 1 is of the paper's scenarios).
std::vector<RunUnit> plan_units(const ExperimentPlan& plan, const fs::path& out, std::vector<std::size_t>& first,
                                std::vector<std::string>& base_distributions) {
  std::vector<RunUnit> units;
  for (const PlanTask& pt : plan.tasks) {
    first.push_back(units.size());
    for (const PlanVariant& pv : pt.variants) {
      const Scenario& sc = pv.scenario;
      // The scenario the variant's runs replay with (`rrtbench plan --scenario`).
      if (!pv.is_base()) {
        fs::create_directories(out / "variants" / pv.name);
        write_file_atomically((out / "variants" / pv.name / (sc.name + ".json")).string(), pv.text);
      }
      RunUnit u;
      u.scenario = &sc;
      u.variant = pv.name;
      u.queries = pt.queries;
      u.collection_seed = plan.base_seed;
      for (const ComponentConfig& p : plan.planners)
        u.planners.push_back(PlannerSetup{p.name, &registered_planner(p.component), planner_section(p, sc)});
      bool learned = false;
      for (const ComponentConfig& s : pt.samplers) {
        const SamplerSpec& spec = sampler_spec(s.component);
        u.samplers.push_back(SamplerSetup{s.name, &spec, s.params});
        const bool planned = std::any_of(plan.planners.begin(), plan.planners.end(), [&](const ComponentConfig& p) {
          return planner_runs_sampler(registered_planner(p.component), spec);
        });
        learned = learned || (pv.runs_sampler(s.name) && planned && spec.needs_distribution);
      }
      if (learned) {
        const fs::path dir = pv.is_base() ? out / "distributions" : out / "distributions" / pv.name;
        fs::create_directories(dir);
        u.distribution_file = (dir / (sc.name + ".json")).string();
        if (fs::exists(u.distribution_file)) {
          u.distribution = load_distribution_file(u.distribution_file, sc);
        } else {
          std::fprintf(stderr, "collecting %s%s (Algorithm 1)\n", sc.name.c_str(),
                       pv.is_base() ? "" : (" variant " + pv.name).c_str());
          u.collect = true;
        }
        if (pv.is_base()) base_distributions.push_back(u.distribution_file);
      }
      units.push_back(std::move(u));
    }
  }
  return units;
}

// The runs already done: those in runs.csv (a finished run of the same configuration) and the
// complete lines of the journal. A run that is not in `mine` is an error naming its line.
std::map<RunKey, RunResult> finished_runs(const std::vector<PlannedRun>& mine, const fs::path& out, bool same_config) {
  std::set<RunKey> wanted;
  for (const PlannedRun& r : mine) wanted.insert(r.key);
  std::map<RunKey, RunResult> done;
  // Row i of runs.csv and of the journal is on line i + 2, after the header.
  auto keep = [&](std::vector<RunResult> rows, const fs::path& from, int first_line) {
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (!wanted.count(rows[i].key))
        throw std::runtime_error(from.string() + ": line " + std::to_string(first_line + static_cast<int>(i)) +
                                 ": run " + rows[i].key.text() + " is not in this plan; remove " + from.string() +
                                 " to redo its runs, or use another --out");
      done[rows[i].key] = std::move(rows[i]);
    }
  };
  const fs::path runs_file = out / "runs.csv";
  if (same_config && fs::exists(runs_file)) keep(read_runs_csv(runs_file.string()), runs_file, 2);
  keep(read_journal((out / "runs.journal.csv").string()), out / "runs.journal.csv", 2);
  return done;
}

/// The tables (runner/tables.h) and DIR/metrics.json.
class TablesSink : public RunSink {
 public:
  TablesSink(std::string paper_dir, std::vector<std::string> distributions, std::string out)
      : paper_dir_(std::move(paper_dir)), distributions_(std::move(distributions)), out_(std::move(out)) {}
  void finish(const std::vector<RunResult>& results) override {
    write_tables(results, paper_dir_, distributions_, out_);
    write_metrics_description(out_);
  }

 private:
  std::string paper_dir_;
  std::vector<std::string> distributions_;
  std::string out_;
};

}  // namespace

int run_experiment(const ExperimentPlan& plan, const ExperimentOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  fs::create_directories(o.out);
  const DirLock lock(o.out.string());  // held to the end: one writer of the directory at a time
  const OrderedJson config = run_config_json(plan, o.shard, o.shards);
  const bool same_config = claim_directory(o.out, config);
  fs::create_directories(o.out / "distributions");
  std::vector<std::size_t> first;
  std::vector<std::string> distribution_files;
  RunEngine engine(plan_units(plan, o.out, first, distribution_files), o.jobs);
  const std::vector<PlannedRun> mine = shard_of(expand_plan(plan), o.shard, o.shards);
  std::map<RunKey, RunResult> done = finished_runs(mine, o.out, same_config);
  std::vector<EngineRun> pending;
  for (const PlannedRun& r : mine)
    if (!done.count(r.key))
      pending.push_back(EngineRun{first[static_cast<std::size_t>(r.task)] + static_cast<std::size_t>(r.variant),
                                  r.planner, r.sampler, r.key, r.seed});
  const bool limited = o.max_runs >= 0 && static_cast<long long>(pending.size()) > o.max_runs;
  if (limited) pending.resize(static_cast<std::size_t>(o.max_runs));

  const fs::path journal_file = o.out / "runs.journal.csv";
  Journal journal(journal_file.string());
  Progress progress(static_cast<int>(mine.size()), static_cast<int>(done.size()));
  JournalSink journal_sink(journal);
  ProgressSink progress_sink(progress);
  std::vector<RunResult> fresh = engine.run(pending, {&journal_sink, &progress_sink}, false);
  if (limited) {
    std::fprintf(stderr, "stopped after --max-runs %lld: %zu of %zu runs done; run the same command again to resume\n",
                 o.max_runs, done.size() + pending.size(), mine.size());
    return 3;
  }

  std::vector<RunResult> rows;
  for (auto& [key, row] : done) rows.push_back(std::move(row));
  rows.insert(rows.end(), std::make_move_iterator(fresh.begin()), std::make_move_iterator(fresh.end()));
  std::sort(rows.begin(), rows.end(), run_order);
  RunsCsvSink runs_csv(o.out / "runs.csv");
  TablesSink tables(o.paper_dir, distribution_files, o.out.string());
  for (RunSink* sink : std::initializer_list<RunSink*>{&runs_csv, &tables}) sink->finish(rows);
  ManifestInputs m{config, o.jobs, rows.size(), pending.size(), 0.0, 0.0};
  for (const RunResult& r : rows) m.planner_time_s += r.metric("time_s");
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  write_manifest(o.out.string(), m, same_config);
  // The same runs as OMPL benchmark logs, for ompl_benchmark_statistics and Planner Arena.
  OmplLogSink(ompl_log_header(o.out), o.out / "ompl").finish(rows);
  fs::remove(journal_file);
  std::fprintf(stderr, "%zu runs in %.1f s (%.1f runs/s) -> %s\n", pending.size(), m.wall_s,
               m.wall_s > 0 ? pending.size() / m.wall_s : 0.0, o.out.c_str());
  return 0;
}

}  // namespace rrtbench::cli
