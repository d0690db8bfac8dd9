#pragma once
// A results directory's runs as OMPL benchmark logs, the text format of
// ompl::tools::Benchmark::saveResultsToStream (OMPL 1.5) that `ompl_benchmark_statistics` turns
// into the SQLite database Planner Arena plots. One log per (task, variant): DIR/ompl/TASK.log,
// or TASK.VARIANT.log for a plan variant.
//
// The header: "rrtbench version V", the experiment (plan name, task, variant), its properties
// (task, variant, scenario hash, plan hash, commit, draw), the host, the date
// runs.csv was written, the setup text, the CPU, the base seed, no time or memory limit ("inf":
// the budget is iterations), the runs per planner, the planner time summed, and OMPL's status enum.
// Then one block per planner configuration, named control_PLANNER_SAMPLER, with its common
// properties and one line per run. Each run's properties use OMPL's names where OMPL has the
// property: solved BOOLEAN (success), time REAL (time_s), graph states INTEGER (tree_vertices),
// status ENUM (Exact solution, or Timeout when the budget ran out); then `path length REAL`
// (path_length_m, metres), every other run metric by its runs.csv column (underscores as spaces:
// iterations, path vertices, collision checks, connectivity, ...) and the run's query, trial and
// seed. A metric summarised over successful runs (the path's) is empty on a failed run, so the
// database's averages are table.csv's; so is any value that is not finite.
#include <ctime>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "runner/runs_csv.h"

namespace rrtbench::cli {

struct OmplLogHeader {
  std::string plan;       // the plan's name (run_config.json / manifest.json "config")
  std::string plan_hash;
  std::string commit;
  std::string host;
  std::string cpu;
  std::string date;       // ISO 8601, UTC
  std::string draw;       // the plan's bin draw method
  std::uint64_t base_seed = 0;
  std::map<std::pair<std::string, std::string>, std::string> scenario_hash;  // per (task, variant)
  std::map<std::pair<std::string, std::string>, double> time_limit_s;  // per (task, variant); absent: none
  std::string setup;  // the setup text; empty: a reproduce run's description
  std::map<std::string, std::string> implementation;  // per planner name; absent: "rrtbench"
};

/// OMPL 1.5's ompl::base::PlannerStatus::StatusType values in order, as asString() spells them
/// (the ompl_bridge test checks them against OMPL itself): the log's status enum.
const std::vector<std::string>& ompl_status_names();

/// File name (TASK.log or TASK.VARIANT.log) -> the log's text, for every (task, variant) of rows.
std::map<std::string, std::string> ompl_logs(const std::vector<RunResult>& rows, const OmplLogHeader& header);

/// The header's machine text from a manifest's "machine" object (nlohmann::json or ordered_json):
/// "CPU, N hardware threads, SYSTEM", a merge's joined values as they are.
template <class JsonObject>
std::string machine_text(const JsonObject& machine) {
  auto text = [&](const char* key, const char* absent) {
    if (!machine.contains(key)) return std::string(absent);
    const auto& v = machine[key];
    return v.is_string() ? v.template get<std::string>() : v.dump();
  };
  return text("cpu", "") + ", " + text("hardware_threads", "0") + " hardware threads, " + text("system", "");
}

/// t as ISO 8601 in UTC, seconds: the header's date.
std::string iso_utc(std::time_t t);

/// The header of results directory `dir`, from its manifest.json and the modification time of
/// its runs.csv (now, when there is none yet: a merge writes runs.csv last). Throws
/// std::runtime_error naming the file when the manifest is missing or malformed.
OmplLogHeader ompl_log_header(const std::filesystem::path& dir);

/// Writes ompl_logs(rows, header) into out_dir (created). `owned`: out_dir is the results
/// directory's own ompl/, and the caller holds that directory's lock (runner/dir_lock.h); it is
/// replaced as a set: the logs are written into a new directory beside it (.ompl.new), which is
/// swapped with the old one in one step (renameat2's RENAME_EXCHANGE), so a reader sees the old
/// set or the new one, never a mix; the old set's other *.log files (an earlier configuration's)
/// go with it, files that are not logs are linked into the new set; a kill at any point loses
/// neither set. A directory named by the user gets each file atomically and keeps its other
/// files. Throws std::runtime_error when rows is empty or a write fails.
void write_ompl_logs(const std::vector<RunResult>& rows, const OmplLogHeader& header, const std::filesystem::path& out_dir,
                     bool owned);

}  // namespace rrtbench::cli
