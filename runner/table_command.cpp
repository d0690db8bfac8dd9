// rrtbench table DIR1 [DIR2 ...] --out DIR [--paper results/paper]: merges the runs.csv,
// distributions/ and variants/ of one or more experiment directories (shards of one experiment,
// or a single directory) into DIR -- runs.csv in run order, the distributions, the variants'
// scenarios, a manifest.json saying where the runs came from, the OMPL logs of them all -- and
// writes the
// aggregated tables beside the paper's (runner/tables.h) there, replacing an earlier merge's
// outputs whole. Several directories must be exactly the shards 1..N of one configuration
// (their run_config.json, runner/experiment.h).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "core/distribution_file.h"
#include "core/json_reader.h"
#include "core/text_file.h"
#include "runner/args.h"
#include "runner/atomic_file.h"
#include "runner/commands.h"
#include "runner/dir_lock.h"
#include "runner/engine/sinks.h"
#include "runner/experiment.h"
#include "runner/manifest.h"
#include "runner/ompl_log.h"
#include "runner/run_outputs.h"
#include "runner/runs_csv.h"
#include "runner/tables.h"

namespace rrtbench::cli {
namespace {

namespace fs = std::filesystem;

struct DistributionFile {
  std::string path;   // where it was read
  std::string name;   // its path in distributions/ (VARIANT/NAME.json for a plan variant's), kept in the output
  std::string task;   // its "scenario"
  std::string bytes;  // copied as they are
  nlohmann::json json;
};

DistributionFile read_distribution(const fs::path& path, const fs::path& dir) {
  DistributionFile d{path.string(), path.lexically_relative(dir).generic_string(), "", read_text_file_or_throw(path.string()), {}};
  d.json = parse_json_or_throw(d.bytes, d.path);
  try {
    if (!d.json.is_object() || !d.json.contains("format") ||
        (d.json["format"] != kDistributionFormat && d.json["format"] != kDistributionFormatV1))
      throw std::runtime_error(std::string("not a distribution file (no \"format\": \"") +
                               kDistributionFormat + "\")");
    if (!d.json.contains("scenario") || !d.json["scenario"].is_string())
      throw std::runtime_error("no \"scenario\" string naming the scenario it was collected for");
    d.task = d.json["scenario"].get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(d.path + ": not a distribution file: " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(d.path + ": " + e.what());
  }
  return d;
}

// DIR/*.json and DIR/*/*.json (a plan variant's files), sorted; none when DIR is not there.
std::vector<fs::path> json_files(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
    if (e.is_directory())
      for (const auto& f : fs::directory_iterator(e.path()))
        if (f.is_regular_file() && f.path().extension() == ".json") files.push_back(f.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// An input directory: its runs.csv and, when it has one, its run_config.json.
struct Input {
  std::string dir;
  std::optional<Json> config;
};

Input read_input(const std::string& dir) {
  if (!fs::is_directory(dir)) throw std::runtime_error(dir + ": not a directory");
  const fs::path d(dir);
  if (!fs::exists(d / "runs.csv") && fs::exists(d / "runs.journal.csv"))
    throw std::runtime_error(dir + ": an unfinished run (runs.journal.csv, no runs.csv yet); rerun its reproduce "
                             "command to finish it");
  Input in{dir, std::nullopt};
  const fs::path file = d / "run_config.json";
  if (!fs::exists(file)) return in;
  Json config = parse_json_or_throw(read_text_file_or_throw(file.string()), file.string());
  if (!config.is_object() || !config.contains("shard") || !config["shard"].is_string())
    throw std::runtime_error(file.string() + ": not a run configuration (a JSON object with \"shard\": \"K/N\")");
  in.config = std::move(config);
  return in;
}

// K and N of a configuration's "shard": "K/N".
std::pair<int, int> shard_number(const Input& in) {
  const std::string text = (*in.config)["shard"].get<std::string>();
  const std::string where = (fs::path(in.dir) / "run_config.json").string() + ": shard";
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw std::runtime_error(where + ": \"" + text + "\" is not K/N");
  const int n = static_cast<int>(parse_integer(text.substr(slash + 1), where, 1, 1'000'000));
  return {static_cast<int>(parse_integer(text.substr(0, slash), where, 1, n)), n};
}

// What must agree between the shards of one configuration: all of run_config.json but the shard
// and the paths of the plan and the scenarios, which differ between checkouts of one tree (their
// contents are in plan_hash and scenario_hash).
Json comparable(Json config) {
  config.erase("shard");
  config.erase("plan");
  if (config.contains("tasks") && config["tasks"].is_array())
    for (Json& task : config["tasks"])
      if (task.is_object()) task.erase("scenario");
  return config;
}

// The inputs are exactly the shards 1..N of one configuration. One directory without
// run_config.json (written before there was one, or by hand) is taken alone, as there is nothing
// to check it against; among several, nothing would say they are parts of one experiment.
void check_shards(const std::vector<Input>& inputs) {
  for (const Input& in : inputs)
    if (!in.config && inputs.size() > 1)
      throw std::runtime_error(in.dir + ": no run_config.json, so nothing says which shard of which configuration "
                               "it holds; table merges several directories only when each is a shard written by "
                               "rrtbench reproduce --shard K/N");
  if (!inputs.front().config) return;
  const Json first = comparable(*inputs.front().config);
  const int n = shard_number(inputs.front()).second;
  std::map<int, std::string> shards;  // K -> its directory
  for (const Input& in : inputs) {
    const Json config = comparable(*in.config);
    if (config != first)
      throw std::runtime_error(inputs.front().dir + " and " + in.dir + " are not shards of one configuration: " +
                               "their run_config.json differ in " + run_config_difference(first, config));
    const auto [k, shard_count] = shard_number(in);
    if (shard_count != n)
      throw std::runtime_error(inputs.front().dir + " is one of " + std::to_string(n) + " shards, " + in.dir +
                               " one of " + std::to_string(shard_count));
    const auto [it, inserted] = shards.emplace(k, in.dir);
    if (!inserted)
      throw std::runtime_error("shard " + std::to_string(k) + "/" + std::to_string(n) + " is given twice: " +
                               it->second + " and " + in.dir);
  }
  constexpr int kNamed = 10;
  std::string missing;
  int count = 0;
  for (int k = 1; k <= n; ++k) {
    if (shards.count(k)) continue;
    if (++count <= kNamed) missing += (count > 1 ? ", " : "") + std::to_string(k) + "/" + std::to_string(n);
  }
  if (count > kNamed) missing += " and " + std::to_string(count - kNamed) + " more";
  if (count > 0)
    throw std::runtime_error(std::string(count > 1 ? "shards " : "shard ") + missing +
                             " of this configuration not given: the merge would lack their runs");
}

// The timing metrics' columns, which differ between two runs of the same thing.
std::string timing_columns() {
  std::string out;
  for (const RunMetricSpec& m : run_metrics())
    if (m.timing) out += (out.empty() ? "" : ", ") + m.column;
  return out;
}

// Removes `dir` when the lock file is all it holds. Called with the lock held: a process that
// opens the lock file meanwhile finds it locked, and one that comes after makes both anew.
void remove_if_only_the_lock(const fs::path& dir) {
  std::error_code ignored;  // best effort, on the way out of a failure already reported
  for (const auto& e : fs::directory_iterator(dir, ignored))
    if (e.path().filename() != kLockFileName) return;
  fs::remove(dir / kLockFileName, ignored);
  fs::remove(dir, ignored);
}

// Every run key exactly once over all directories, in run order.
std::vector<RunResult> merged_runs(const std::vector<std::string>& dirs) {
  std::map<RunKey, std::pair<RunResult, std::string>> runs;  // key -> (row, the file it came from)
  for (const std::string& dir : dirs) {
    const std::string file = (fs::path(dir) / "runs.csv").string();
    for (RunResult& row : read_runs_csv(file)) {
      const RunKey key = row.key;
      const auto [it, inserted] = runs.emplace(key, std::pair{row, file});
      if (inserted) continue;
      const RunResult& first = it->second.first;
      const std::string how =
          to_csv_line(first) == to_csv_line(row)                           ? "identical rows: do the shards overlap?"
          : to_csv_line_without_time(first) == to_csv_line_without_time(row) ? "the rows differ only in the timing columns (" + timing_columns() +
                                                                                 "): the same run done twice; do the shards overlap?"
                                                                           : "with different results";
      throw std::runtime_error(row.key.text() + " appears twice: in " + it->second.second + " and in " + file + " (" +
                               how + ")");
    }
  }
  std::vector<RunResult> rows;
  rows.reserve(runs.size());
  for (auto& [key, value] : runs) rows.push_back(std::move(value.first));
  std::sort(rows.begin(), rows.end(), run_order);
  return rows;
}

// The files a merge carries over: the distributions, one per (task, variant), the same in every
// directory that has one (a variant's in distributions/VARIANT/), and the variants' scenarios
// (variants/VARIANT/*.json), so the merge replays as its shards do.
struct MergedFiles {
  std::vector<DistributionFile> distributions;
  std::map<std::string, std::pair<std::string, std::string>> variant_scenarios;  // relative path -> (source, bytes)
};

void merge_distributions(const std::string& dir, std::vector<DistributionFile>& kept) {
  const fs::path sub = fs::path(dir) / "distributions";
  if (fs::exists(sub) && !fs::is_directory(sub)) throw std::runtime_error(sub.string() + ": not a directory");
  for (const fs::path& p : json_files(sub)) {
    DistributionFile d = read_distribution(p, sub);
    const fs::path variant = fs::path(d.name).parent_path();
    const auto same_task = std::find_if(kept.begin(), kept.end(), [&](const auto& k) {
      return k.task == d.task && fs::path(k.name).parent_path() == variant;
    });
    if (same_task != kept.end()) {
      if (same_task->json != d.json)
        throw std::runtime_error("the distributions for " + d.task + (variant.empty() ? "" : " variant " + variant.string()) +
                                 " differ: " + same_task->path + " and " + d.path);
      continue;
    }
    const auto same_name = std::find_if(kept.begin(), kept.end(), [&](const auto& k) { return k.name == d.name; });
    if (same_name != kept.end())
      throw std::runtime_error(same_name->path + " (" + same_name->task + ") and " + d.path + " (" + d.task +
                               ") have the same file name");
    kept.push_back(std::move(d));
  }
}

MergedFiles merged_files(const std::vector<std::string>& dirs) {
  MergedFiles files;
  for (const std::string& dir : dirs) {
    merge_distributions(dir, files.distributions);
    const fs::path variants = fs::path(dir) / "variants";
    for (const fs::path& p : json_files(variants)) {
      const std::string name = p.lexically_relative(variants).generic_string();
      std::string bytes = read_text_file_or_throw(p.string());
      const auto [it, inserted] = files.variant_scenarios.emplace(name, std::pair{p.string(), bytes});
      if (!inserted && it->second.second != bytes)
        throw std::runtime_error("the variant scenarios " + it->second.first + " and " + p.string() +
                                 " differ: are these shards of one configuration?");
    }
  }
  return files;
}

// Where the runs came from, and (from that) the OMPL logs of the whole merge: a shard's are of
// its runs only. A configuration not written by reproduce (made by hand) may lack what the logs'
// header says: then the merge has no logs, and says why; a failure to write them is an error.
void write_merge_provenance(const std::vector<std::string>& dirs, const std::string& out,
                            const std::vector<RunResult>& rows) {
  std::optional<OmplLogHeader> header;
  if (write_merge_manifest(out, dirs, rows.size())) {
    try {
      header = ompl_log_header(out);
    } catch (const std::runtime_error& e) {
      std::cerr << "table: warning: no OMPL benchmark logs: " << e.what() << "\n";
    }
  } else {
    std::cerr << "table: warning: no manifest.json and no OMPL benchmark logs: " << dirs.front()
              << " has no run_config.json, so nothing says what its runs are of\n";
  }
  if (header) OmplLogSink(*header, fs::path(out) / "ompl").finish(rows);
}

// The merge of `dirs` into `out`, which this process has locked.
void merge(const std::vector<std::string>& dirs, const std::string& out, const std::string& paper) {
  std::vector<Input> directories;
  for (const std::string& dir : dirs) directories.push_back(read_input(dir));
  check_shards(directories);
  for (const std::string& dir : dirs)
    if (fs::exists(out) && fs::equivalent(out, dir))
      throw std::runtime_error("--out " + out + " is also an input (" + dir +
                               "): the merge would overwrite what it reads; write it to another directory");
  if (fs::exists(fs::path(out) / "run_config.json"))
    throw std::runtime_error("--out " + out + " holds a reproduce run (run_config.json): a merge there would sit "
                             "beside another run's configuration; write it to a directory of its own");
  const std::vector<RunResult> rows = merged_runs(dirs);
  const MergedFiles files = merged_files(dirs);

  // Output. The earlier merge's outputs go first, runs.csv first, and runs.csv is written last:
  // as for a reproduce run (runner/run_outputs.h), a directory with a runs.csv is a finished
  // result, so a kill or a failure at any moment leaves the old merge or an incomplete set that
  // no command takes for one, never a mix. Outputs beside no runs.csv may be anyone's (a draft's
  // figures): they are not ours to remove.
  const std::vector<fs::path> old = run_outputs(out);
  if (!old.empty() && old.front().filename() != "runs.csv")
    throw std::runtime_error(out + " holds " + output_names(out, old) +
                             " but no runs.csv: not a finished merge; use another --out or remove them");
  remove_run_outputs(out);
  std::vector<std::string> sources;  // Table 1 is of the paper's scenarios: the base variants'
  for (const DistributionFile& d : files.distributions)
    if (fs::path(d.name).parent_path().empty()) sources.push_back(d.path);
  write_tables(rows, paper, sources, out);
  write_metrics_description(out);
  const fs::path out_dist = fs::path(out) / "distributions";
  for (const DistributionFile& d : files.distributions) {
    fs::create_directories((out_dist / d.name).parent_path());
    write_file_atomically((out_dist / d.name).string(), d.bytes);
  }
  for (const auto& [name, source] : files.variant_scenarios) {
    const fs::path to = fs::path(out) / "variants" / name;
    fs::create_directories(to.parent_path());
    write_file_atomically(to.string(), source.second);
  }
  write_merge_provenance(dirs, out, rows);
  RunsCsvSink(fs::path(out) / "runs.csv").finish(rows);

  OrderedJson summary;
  summary["out"] = out;
  summary["directories"] = dirs.size();
  summary["runs"] = rows.size();
  summary["distributions"] = files.distributions.size();
  std::cout << summary.dump() << "\n";
}

}  // namespace

int table_command(const std::vector<std::string>& argv) {
  const Args args(argv, {"out", "paper"});
  if (args.positional().empty()) throw UsageError("table needs at least one experiment directory");
  const std::string out = args.required("out");
  const std::string paper = args.get("paper").value_or("results/paper");
  check_out_is_not_paper(out, paper);
  check_paper_files(paper);  // before an earlier merge in `out` is removed
  // Locked before any check on `out`, so no reproduce can start there between the checks and
  // the writes; a directory made only for this is removed again when the merge fails.
  const bool created = fs::create_directories(out);
  const DirLock lock(out);  // held to the end: one writer of the directory at a time
  try {
    merge(args.positional(), out, paper);
  } catch (...) {
    if (created) remove_if_only_the_lock(out);
    throw;
  }
  return 0;
}

}  // namespace rrtbench::cli
