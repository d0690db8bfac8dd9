#include "runner/ompl_log.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <set>
#include <stdexcept>

#include <fcntl.h>
#include <sys/stat.h>

#include "core/json_reader.h"
#include "core/text_file.h"
#include "runner/atomic_file.h"
#include "runner/csv.h"
#include "runner/engine/planners.h"

namespace rrtbench::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kTimeout = 4;
constexpr int kExactSolution = 6;

// runs.csv columns that OMPL has a name of its own for.
struct Renamed {
  const char* column;
  const char* property;  // OMPL's "name TYPE"
};
constexpr Renamed kRenamed[] = {{"success", "solved BOOLEAN"},
                                {"time_s", "time REAL"},
                                {"tree_vertices", "graph states INTEGER"},
                                {"path_length_m", "path length REAL"}};

std::string property_of(const RunMetricSpec& m) {
  for (const Renamed& r : kRenamed)
    if (m.column == r.column) return r.property;
  std::string name = m.column;
  std::replace(name.begin(), name.end(), '_', ' ');
  switch (m.kind) {
    case MetricKind::kBoolean: return name + " BOOLEAN";
    case MetricKind::kInteger: return name + " INTEGER";
    case MetricKind::kReal: return name + " REAL";
  }
  return name;
}

std::string value_text(const RunMetricSpec& m, double v) {
  if (!std::isfinite(v)) return "";  // the parser turns only "nan" and "inf" into NULL, not "-inf"
  switch (m.kind) {
    case MetricKind::kBoolean: return v != 0.0 ? "1" : "0";
    case MetricKind::kInteger: return std::to_string(static_cast<long long>(v));
    case MetricKind::kReal: return exact_number(v);
  }
  return "";
}

struct Block {
  std::string planner, sampler;
  std::vector<const RunResult*> runs;
};

// The properties of every run, sorted by name as OMPL writes them; each a metric index, or a
// negative code for the run's status, query, trial and seed.
enum Extra { kStatus = -1, kQuery = -2, kTrial = -3, kSeed = -4 };
using Properties = std::vector<std::pair<std::string, int>>;

Properties run_properties() {
  Properties props = {{"status ENUM", kStatus}, {"query INTEGER", kQuery}, {"trial INTEGER", kTrial}, {"seed INTEGER", kSeed}};
  const auto& metrics = run_metrics();
  for (std::size_t i = 0; i < metrics.size(); ++i) props.emplace_back(property_of(metrics[i]), static_cast<int>(i));
  std::sort(props.begin(), props.end());
  return props;
}

// The log's experiment part, up to and including the number of planners.
std::string experiment_text(const std::string& task, const std::string& variant, const std::vector<Block>& blocks,
                            const OmplLogHeader& h) {
  std::size_t runs_per_planner = 0;
  double total_time = 0.0;
  const int time_index = run_metric_index("time_s");
  for (const Block& b : blocks) {
    runs_per_planner = std::max(runs_per_planner, b.runs.size());
    for (const RunResult* r : b.runs) total_time += r->metrics[static_cast<std::size_t>(time_index)];
  }
  const auto hash = h.scenario_hash.find({task, variant});
  const auto limit = h.time_limit_s.find({task, variant});
  const bool time_limited = limit != h.time_limit_s.end();
  std::string out = "rrtbench version " RRTBENCH_VERSION "\n";
  // One token: ompl_benchmark_statistics reads the name as the line's last word.
  out += "Experiment " + h.plan + "_" + task + (variant == kBaseVariant ? "" : "_" + variant) + "\n";
  const std::vector<std::pair<std::string, std::string>> experiment = {
      {"task TEXT", task},
      {"variant TEXT", variant},
      {"scenario_hash TEXT", hash == h.scenario_hash.end() ? "" : hash->second},
      {"plan_name TEXT", h.plan},
      {"plan_hash TEXT", h.plan_hash},
      {"git_commit TEXT", h.commit},
      {"draw TEXT", h.draw}};
  // (ompl_benchmark_statistics cannot read a property without a value: those are left out)
  const auto given = std::count_if(experiment.begin(), experiment.end(), [](const auto& p) { return !p.second.empty(); });
  out += std::to_string(given) + " experiment properties\n";
  for (const auto& [name, value] : experiment)
    if (!value.empty()) out += name + " = " + value + "\n";
  out += "Running on " + (h.host.empty() ? std::string("UNKNOWN") : h.host) + "\n";
  out += "Starting at " + h.date + "\n";
  const std::string setup =
      !h.setup.empty() ? h.setup
                       : "rrtbench reproduce of plan " + h.plan + " (hash " + h.plan_hash + "), scenario " + task +
                             (variant == kBaseVariant ? std::string() : ", variant " + variant) +
                             ". Each run is one random query's start and one trial's seed. A run stops as its "
                             "planner does: rrt at the first solution (MSL's goal test) or when the scenario's "
                             "iteration budget (planner.max_iterations) is spent, sst after the whole budget (any "
                             "vertex within the goal tolerance)" +
                             (time_limited ? std::string(", or either when the time limit is spent (then its results "
                                                         "depend on the machine). No memory limit.")
                                           : std::string(". No time or memory limit."));
  out += "<<<|\n" + setup + "\n|>>>\n";
  out += "<<<|\n" + h.cpu + "\n|>>>\n";
  out += std::to_string(h.base_seed) + " is the random seed\n";
  out += (time_limited ? exact_number(limit->second) : std::string("inf")) + " seconds per run\n";
  out += "inf MB per run\n";
  out += std::to_string(runs_per_planner) + " runs per planner\n";
  out += exact_number(total_time) + " seconds spent to collect the data\n";
  out += "1 enum type\nstatus";
  // (appended piece by piece: GCC 12's -Wrestrict misfires on "literal" + string chains here)
  for (const std::string& s : ompl_status_names()) out.append("|").append(s);
  out.append("\n").append(std::to_string(blocks.size())).append(" planners\n");
  return out;
}

// One planner configuration's block: its common properties, the run properties, a line per run.
std::string block_text(const Block& b, const Properties& props, const OmplLogHeader& h) {
  const auto& metrics = run_metrics();
  std::string out = "control_" + b.planner + "_" + b.sampler + "\n";
  const auto impl = h.implementation.find(b.planner);
  const std::vector<std::pair<std::string, std::string>> common = {
      {"implementation", impl == h.implementation.end() ? "rrtbench" : impl->second},
      {"planner", b.planner},
      {"sampler", b.sampler}};
  out += std::to_string(common.size()) + " common properties\n";
  for (const auto& [name, value] : common) out += name + " = " + value + "\n";
  out += std::to_string(props.size()) + " properties for each run\n";
  for (const auto& p : props) out += p.first + "\n";
  out += std::to_string(b.runs.size()) + " runs\n";
  for (const RunResult* r : b.runs) {
    for (const auto& [name, index] : props) {
      switch (index) {
        case kStatus: out += std::to_string(r->success() ? kExactSolution : kTimeout); break;
        case kQuery: out += std::to_string(r->key.query); break;
        case kTrial: out += std::to_string(r->key.trial); break;
        case kSeed: out += std::to_string(r->seed); break;
        default: {
          const RunMetricSpec& m = metrics[static_cast<std::size_t>(index)];
          // A path metric of a failed run is no value (table.csv leaves it out too).
          if (m.summary != MetricSummary::kMeanOverSuccesses || r->success())
            out += value_text(m, r->metrics[static_cast<std::size_t>(index)]);
        }
      }
      out += "; ";
    }
    out += "\n";
  }
  out += ".\n";
  return out;
}

std::string log_text(const std::string& task, const std::string& variant, const std::vector<Block>& blocks,
                     const OmplLogHeader& h) {
  const Properties props = run_properties();
  std::string out = experiment_text(task, variant, blocks, h);
  for (const Block& b : blocks) out += block_text(b, props, h);
  return out;
}

std::string file_name(const std::string& task, const std::string& variant) {
  return task + (variant == kBaseVariant ? "" : "." + variant) + ".log";
}

}  // namespace

const std::vector<std::string>& ompl_status_names() {
  static const std::vector<std::string> names = {"Unknown status", "Invalid start",  "Invalid goal",
                                                 "Unrecognized goal type", "Timeout", "Approximate solution",
                                                 "Exact solution", "Crash",
                                                 // OMPL 1.5's asString() has no case for ABORT: its default
                                                 "Unknown status"};
  return names;
}

std::map<std::string, std::string> ompl_logs(const std::vector<RunResult>& rows, const OmplLogHeader& header) {
  // (task, variant) -> its blocks in (planner, sampler) order, runs in run order.
  std::map<std::pair<std::string, std::string>, std::map<std::pair<std::string, std::string>, Block>> groups;
  std::vector<const RunResult*> ordered;
  for (const RunResult& r : rows) ordered.push_back(&r);
  std::sort(ordered.begin(), ordered.end(), [](const RunResult* a, const RunResult* b) { return a->key < b->key; });
  for (const RunResult* r : ordered) {
    Block& b = groups[{r->key.task, r->key.variant}][{r->key.planner, r->key.sampler}];
    b.planner = r->key.planner;
    b.sampler = r->key.sampler;
    b.runs.push_back(r);
  }
  std::map<std::string, std::string> out;
  for (const auto& [tv, blocks] : groups) {
    std::vector<Block> list;
    for (const auto& [ps, b] : blocks) list.push_back(b);
    out[file_name(tv.first, tv.second)] = log_text(tv.first, tv.second, list, header);
  }
  return out;
}

OmplLogHeader ompl_log_header(const fs::path& dir) {
  const std::string path = (dir / "manifest.json").string();
  const Json m = parse_json_or_throw(read_text_file_or_throw(path), path);
  OmplLogHeader h;
  try {
    const Json& config = m.at("config");
    h.plan = config.at("plan").get<std::string>();
    h.plan = fs::path(h.plan).stem().string();
    h.plan_hash = config.at("plan_hash").get<std::string>();
    h.base_seed = config.at("base_seed").get<std::uint64_t>();
    h.draw = config.at("draw").get<std::string>();
    // A peer library's planner says so (a plain name, or a configured entry's component).
    for (const Json& p : config.value("planners", Json::array())) {
      const std::string name = p.is_string() ? p.get<std::string>() : p.at("name").get<std::string>();
      const auto spec = registered_planners().find(p.is_string() ? name : p.at("planner").get<std::string>());
      if (spec != registered_planners().end() && !spec->second.implementation.empty())
        h.implementation[name] = spec->second.implementation;
    }
    // Keyed by the scenario file's stem, which names the task in runs.csv for every scenario here.
    for (const Json& t : config.at("tasks")) {
      const std::string task = fs::path(t.at("scenario").get<std::string>()).stem().string();
      h.scenario_hash[{task, std::string(kBaseVariant)}] = t.at("scenario_hash").get<std::string>();
      if (t.contains("time_limit_s")) h.time_limit_s[{task, std::string(kBaseVariant)}] = t.at("time_limit_s").get<double>();
      for (const Json& v : t.value("variants", Json::array())) {
        h.scenario_hash[{task, v.at("name").get<std::string>()}] = v.at("scenario_hash").get<std::string>();
        if (v.contains("time_limit_s")) h.time_limit_s[{task, v.at("name").get<std::string>()}] = v.at("time_limit_s").get<double>();
      }
    }
    h.commit = m.at("git_commit").get<std::string>() + (m.value("git_dirty", false) ? " (with uncommitted changes)" : "");
    const Json& machine = m.at("machine");
    h.host = machine.value("host", "");
    h.cpu = machine_text(machine);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not an rrtbench manifest (" + e.what() + ")");
  }
  // The date the experiment's runs.csv was last written, in UTC.
  struct stat st {};
  if (::stat((dir / "runs.csv").c_str(), &st) == 0)
    h.date = iso_utc(st.st_mtime);
  else if (errno == ENOENT)
    h.date = iso_utc(std::time(nullptr));
  else
    throw std::runtime_error((dir / "runs.csv").string() + ": cannot stat: " + std::strerror(errno));
  return h;
}

std::string iso_utc(std::time_t t) {
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  return text;
}

void write_ompl_logs(const std::vector<RunResult>& rows, const OmplLogHeader& header, const fs::path& out_dir,
                     bool owned) {
  if (rows.empty()) throw std::runtime_error("no runs to write as OMPL benchmark logs");
  const auto logs = ompl_logs(rows, header);
  if (!owned) {
    fs::create_directories(out_dir);
    for (const auto& [name, text] : logs) write_file_atomically((out_dir / name).string(), text);
    return;
  }
  // The directory's own set: one writer at a time (the caller holds the results directory's
  // lock), so the names beside it are this write's. What a write killed at any point left:
  //  - `old` without out_dir (killed between the fallback's two renames): the whole old set,
  //    put back first;
  //  - `fresh`: a new set not yet swapped in, or after the swap the old one; either holds only
  //    copies or links of files that are also in out_dir, so it is removed.
  // (appended: GCC 12's -Wrestrict misfires on "literal" + string chains)
  const auto beside = [&](const char* suffix) { return out_dir.parent_path() / std::string(".").append(out_dir.filename().string()).append(suffix); };
  const fs::path fresh = beside(".new"), old = beside(".old");
  if (!fs::exists(out_dir) && fs::exists(old)) fs::rename(old, out_dir);
  fs::remove_all(old);
  fs::remove_all(fresh);
  fs::create_directories(fresh);
  for (const auto& [name, text] : logs) write_file_atomically((fresh / name).string(), text);
  if (!fs::exists(out_dir)) {
    fs::rename(fresh, out_dir);
    return;
  }
  // What is not a log is not ours to drop: linked (copied where links fail) into the new set, so
  // it stays in out_dir until the swap and is in the new set after it.
  for (const auto& e : fs::directory_iterator(out_dir)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".log" || atomic_write_target(name)) continue;
    std::error_code linked;
    fs::copy(e.path(), fresh / name, fs::copy_options::recursive | fs::copy_options::create_hard_links, linked);
    if (linked) {
      fs::remove_all(fresh / name);
      fs::copy(e.path(), fresh / name, fs::copy_options::recursive);
    }
  }
  if (::renameat2(AT_FDCWD, fresh.c_str(), AT_FDCWD, out_dir.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(fresh);  // now the old set
    return;
  }
  if (errno != EINVAL && errno != ENOSYS)
    throw std::runtime_error(out_dir.string() + ": cannot swap in the new logs (" + fresh.string() +
                             "): " + std::strerror(errno));
  // A filesystem without the exchange (some NFS): two renames, with a moment between them when
  // out_dir is absent (a reader finds no logs, never a mix of two sets; the next write restores
  // `old` if a kill lands there).
  fs::rename(out_dir, old);
  fs::rename(fresh, out_dir);
  fs::remove_all(old);
}

}  // namespace rrtbench::cli
