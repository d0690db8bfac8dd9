// rrtbench table DIR1 [DIR2 ...] --out DIR [--paper results/paper]: merges the runs.csv and
// distributions/*.json of one or more experiment directories (shards of one experiment, or a
// single directory) into DIR -- runs.csv in run order, the distributions -- and writes the
// aggregated tables beside the paper's (runner/tables.h) there.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "core/distribution_file.h"
#include "core/json_reader.h"
#include "runner/args.h"
#include "runner/atomic_file.h"
#include "runner/commands.h"
#include "runner/dir_lock.h"
#include "runner/manifest.h"
#include "runner/runs_csv.h"
#include "runner/tables.h"

namespace rrtbench::cli {
namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct DistributionFile {
  std::string path;   // where it was read
  std::string name;   // its file name, kept in the output
  std::string task;   // its "scenario"
  std::string bytes;  // copied as they are
  nlohmann::json json;
};

DistributionFile read_distribution(const fs::path& path) {
  DistributionFile d{path.string(), path.filename().string(), "", slurp(path.string()), {}};
  d.json = parse_json_or_throw(d.bytes, d.path);
  try {
    if (!d.json.is_object() || !d.json.contains("format") || d.json["format"] != kDistributionFormat)
      throw std::runtime_error(std::string("not a distribution file (no \"format\": \"") +
                               kDistributionFormat + "\")");
    d.task = d.json.at("scenario").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(d.path + ": not a distribution file: " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(d.path + ": " + e.what());
  }
  return d;
}

}  // namespace

int table_command(const std::vector<std::string>& argv) {
  const Args args(argv, {"out", "paper"});
  if (args.positional().empty()) throw UsageError("table needs at least one experiment directory");
  const std::string out = args.required("out");
  const std::string paper = args.get("paper").value_or("results/paper");
  const std::vector<std::string>& dirs = args.positional();

  // Runs: every run key exactly once over all directories.
  std::map<RunKey, std::pair<RunRow, std::string>> runs;  // key -> (row, the file it came from)
  for (const std::string& dir : dirs) {
    if (!fs::is_directory(dir)) throw std::runtime_error(dir + ": not a directory");
    const std::string file = (fs::path(dir) / "runs.csv").string();
    for (RunRow& row : read_runs_csv(file)) {
      const RunKey key = row.key;
      const auto [it, inserted] = runs.emplace(key, std::pair{row, file});
      if (inserted) continue;
      const bool identical = to_csv_line(it->second.first) == to_csv_line(row);
      throw std::runtime_error(
          row.key.text() + " appears twice: in " + it->second.second + " and in " + file +
          (identical ? " (identical rows: do the shards overlap?)" : " (with different results)"));
    }
  }
  std::vector<RunRow> rows;
  rows.reserve(runs.size());
  for (auto& [key, value] : runs) rows.push_back(std::move(value.first));
  std::sort(rows.begin(), rows.end(), run_order);

  // Distributions: one per task, the same in every directory that has one.
  std::vector<DistributionFile> kept;
  std::set<std::string> inputs;  // canonical paths of every file read
  for (const std::string& dir : dirs) {
    const fs::path sub = fs::path(dir) / "distributions";
    if (!fs::exists(sub)) continue;
    if (!fs::is_directory(sub)) throw std::runtime_error(sub.string() + ": not a directory");
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(sub))
      if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& p : files) {
      DistributionFile d = read_distribution(p);
      inputs.insert(fs::weakly_canonical(p).string());
      const auto same_task = std::find_if(kept.begin(), kept.end(), [&](const auto& k) { return k.task == d.task; });
      if (same_task != kept.end()) {
        if (same_task->json != d.json)
          throw std::runtime_error("the distributions for " + d.task + " differ: " + same_task->path + " and " + d.path);
        continue;
      }
      const auto same_name = std::find_if(kept.begin(), kept.end(), [&](const auto& k) { return k.name == d.name; });
      if (same_name != kept.end())
        throw std::runtime_error(same_name->path + " (" + same_name->task + ") and " + d.path + " (" + d.task +
                                 ") have the same file name");
      kept.push_back(std::move(d));
    }
  }

  // Output. A distribution already in OUT/distributions that no input holds would be stale.
  fs::create_directories(out);
  const DirLock lock(out);  // held to the end: one writer of the directory at a time
  const fs::path out_dist = fs::path(out) / "distributions";
  if (fs::is_directory(out_dist)) {
    std::set<std::string> names;
    for (const auto& d : kept) names.insert(d.name);
    for (const auto& e : fs::directory_iterator(out_dist))
      if (e.path().extension() == ".json" && !names.count(e.path().filename().string()) &&
          !inputs.count(fs::weakly_canonical(e.path()).string()))
        throw std::runtime_error(e.path().string() +
                                 " is not among the inputs' distributions; remove it or choose another --out");
  }
  // The tables first: they check the runs (paired queries) and read the paper's files, so a
  // failure leaves nothing new behind.
  std::vector<std::string> sources;
  for (const DistributionFile& d : kept) sources.push_back(d.path);
  write_tables(rows, paper, sources, out);
  write_metrics_description(out);
  std::string csv = runs_csv_header();
  for (const RunRow& r : rows) csv += to_csv_line(r);
  write_file_atomically((fs::path(out) / "runs.csv").string(), csv);
  if (!kept.empty()) fs::create_directories(out_dist);
  for (const DistributionFile& d : kept) write_file_atomically((out_dist / d.name).string(), d.bytes);

  OrderedJson summary;
  summary["out"] = out;
  summary["directories"] = dirs.size();
  summary["runs"] = rows.size();
  summary["distributions"] = kept.size();
  std::cout << summary.dump() << "\n";
  return 0;
}

}  // namespace rrtbench::cli
