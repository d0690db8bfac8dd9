#include "runner/runs_csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "core/text_file.h"
#include "runner/csv.h"

namespace rrtbench::cli {
namespace {

constexpr std::size_t kKeyColumns = 7;  // task, variant, planner, sampler, query, trial, seed

// Every header rrtbench has written, numbered; the last is today's (runs_csv_header(), which
// run_metrics_test checks): a column added to runs.csv (a metric added to the registry) is a new
// entry here. v1 and v2 were written side by side, by two commands, until v3 replaced both.
struct KnownVersion {
  int number;
  std::string_view header;
  // The version's columns that today's rrtbench reads under another name, or (to "") drops.
  std::vector<std::pair<std::string_view, std::string_view>> renamed;
  // Today's identity columns the version has not, with the value every run of its files had.
  std::vector<std::pair<std::string_view, std::string_view>> implied;
};

const std::vector<KnownVersion>& known_versions() {
  static const std::vector<KnownVersion> versions = {
      // v1 (29e2ac5): `rrtbench-ompl compare`'s runs.csv, results/ompl/ and results/ompl/any_vertex/.
      // Runs of the scenario's own start (today's query -1; seeded then as query 0) with the
      // uniform sampler on the base scenario; goal_distance is no longer a metric.
      {1,
       "scenario,trial,seed,planner,success,iterations,tree_vertices,collision_checks,path_vertices,goal_distance,"
       "time_s",
       {{"scenario", "task"}, {"goal_distance", ""}},
       {{"variant", kBaseVariant}, {"sampler", "uniform"}, {"query", "-1"}}},
      // v2 (a261fef): `rrtbench reproduce`'s: the run's sampler, query and start, added_vertices,
      // connectivity and path_length_m; every run was of the rrt planner on the base scenario.
      {2,
       "task,sampler,query,trial,seed,start_x_m,start_y_m,start_theta_rad,start_vx_mps,start_vy_mps,start_r_radps,"
       "success,iterations,tree_vertices,added_vertices,connectivity,path_vertices,path_length_m,collision_checks,time_s",
       {},
       {{"variant", kBaseVariant}, {"planner", kDefaultPlanner}}},
      // v3 (c0ff5f1): both commands' runs.csv: variant and planner, and the metric registry's
      // first_solution_iteration, first_path_m and best_cost. results/transfer/, results/ompl/sst/.
      {3,
       "task,variant,planner,sampler,query,trial,seed,start_x_m,start_y_m,start_theta_rad,start_vx_mps,start_vy_mps,"
       "start_r_radps,success,iterations,tree_vertices,added_vertices,connectivity,path_vertices,path_length_m,"
       "collision_checks,first_solution_iteration,first_path_m,best_cost,time_s",
       {},
       {}},
  };
  return versions;
}

// Today's columns, in runs_csv_header()'s order.
const std::vector<std::string>& today_columns() {
  static const std::vector<std::string> columns = [] {
    const std::string h = runs_csv_header();
    return split_csv_line(h.substr(0, h.size() - 1), "runs_csv_header()");
  }();
  return columns;
}

int today_index(std::string_view column) {
  const auto& c = today_columns();
  const auto it = std::find(c.begin(), c.end(), column);
  return it == c.end() ? -1 : static_cast<int>(it - c.begin());
}

template <class T>
T parse_number(const std::string& text, const std::string& where, const std::string& column) {
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    throw std::runtime_error(where + ": column " + column + ": \"" + text + "\" is not a number");
  return v;
}

std::string metric_text(const RunMetricSpec& m, double v) {
  if (std::isnan(v)) return "";  // not recorded
  switch (m.kind) {
    case MetricKind::kBoolean: return v != 0.0 ? "1" : "0";
    case MetricKind::kInteger: return std::to_string(static_cast<long long>(v));
    case MetricKind::kReal: return exact_number(v);
  }
  return "";
}

double parse_metric(const RunMetricSpec& m, const std::string& text, const std::string& where) {
  if (text.empty()) return std::numeric_limits<double>::quiet_NaN();  // not recorded
  switch (m.kind) {
    case MetricKind::kBoolean:
      if (text != "0" && text != "1") throw std::runtime_error(where + ": " + m.column + " must be 0 or 1");
      return text == "1" ? 1.0 : 0.0;
    case MetricKind::kInteger: return static_cast<double>(parse_number<long long>(text, where, m.column));
    case MetricKind::kReal: return parse_number<double>(text, where, m.column);
  }
  return 0.0;
}

std::vector<std::string> fields_of(const RunResult& r, bool with_timing) {
  const RunKey& k = r.key;
  std::vector<std::string> f = {k.task, k.variant, k.planner, k.sampler, std::to_string(k.query),
                                std::to_string(k.trial), std::to_string(r.seed)};
  for (int i = 0; i < static_cast<int>(kStartColumns.size()); ++i)
    f.push_back(i < r.dim ? exact_number(r.start[i]) : "");
  const auto& metrics = run_metrics();
  for (std::size_t i = 0; i < metrics.size(); ++i)
    if (with_timing || !metrics[i].timing) f.push_back(metric_text(metrics[i], r.metrics.at(i)));
  return f;
}

}  // namespace


std::string runs_csv_header() {
  std::vector<std::string> h = {"task", "variant", "planner", "sampler", "query", "trial", "seed"};
  for (const auto& c : kStartColumns) h.push_back("start_" + c);
  for (const RunMetricSpec& m : run_metrics()) h.push_back(m.column);
  return csv_line(h);
}

std::string to_csv_line(const RunResult& r) { return csv_line(fields_of(r, true)); }

std::string to_csv_line_without_time(const RunResult& r) {
  std::string line = csv_line(fields_of(r, false));
  line.pop_back();
  return line;
}

int runs_csv_version() { return known_versions().back().number; }

const RunsCsvSchema& RunsCsvSchema::today() {
  static const RunsCsvSchema schema = of_header(runs_csv_header().substr(0, runs_csv_header().size() - 1), "runs_csv_header()");
  return schema;
}

RunsCsvSchema RunsCsvSchema::of_header(const std::string& line, const std::string& where) {
  const std::vector<std::string> names = split_csv_line(line, where);
  std::set<std::string> seen;
  for (const std::string& name : names)
    if (!seen.insert(name).second) throw std::runtime_error(where + ": column \"" + name + "\" appears twice");
  std::vector<std::string> sorted = names;
  std::sort(sorted.begin(), sorted.end());
  const KnownVersion* known = nullptr;
  for (const KnownVersion& v : known_versions()) {
    std::vector<std::string> columns = split_csv_line(std::string(v.header), "runs.csv version");
    std::sort(columns.begin(), columns.end());
    if (columns == sorted) known = &v;
  }
  RunsCsvSchema s;
  if (known) s.version_ = known->number;
  std::vector<bool> given(today_columns().size(), false);
  for (const std::string& name : names) {
    int index = today_index(name);
    if (known)
      for (const auto& [old_name, new_name] : known->renamed)
        if (name == old_name) index = new_name.empty() ? -1 : today_index(new_name);
    if (index < 0 && !known)
      throw std::runtime_error(where + ": unknown column \"" + name + "\" (written by a newer rrtbench?)");
    if (index >= 0) given[static_cast<std::size_t>(index)] = true;
    s.today_index_.push_back(index);
  }
  if (known)
    for (const auto& [column, value] : known->implied) {
      const int index = today_index(column);
      given[static_cast<std::size_t>(index)] = true;
      s.implied_.emplace_back(index, std::string(value));
    }
  // A run is named by its identity and judged by its success: without them a row means nothing.
  const int success = today_index("success");
  for (int i = 0; i < static_cast<int>(given.size()); ++i)
    if (!given[static_cast<std::size_t>(i)] && (i < static_cast<int>(kKeyColumns) || i == success))
      throw std::runtime_error(where + ": no column \"" + today_columns()[static_cast<std::size_t>(i)] +
                               "\" (a runs.csv has task, variant, planner, sampler, query, trial, seed and success)");
  return s;
}

std::optional<RunsCsvSchema> RunsCsvSchema::of_column_count(std::size_t columns) {
  for (const KnownVersion& v : known_versions())
    if (split_csv_line(std::string(v.header), "runs.csv version").size() == columns)
      return of_header(std::string(v.header), "runs.csv version " + std::to_string(v.number));
  return std::nullopt;
}

std::string RunsCsvSchema::version_text() const { return version_ ? std::to_string(*version_) : "unknown"; }

bool RunsCsvSchema::is_today() const {
  if (!implied_.empty() || today_index_.size() != today_columns().size()) return false;
  for (std::size_t i = 0; i < today_index_.size(); ++i)
    if (today_index_[i] != static_cast<int>(i)) return false;
  return true;
}

RunResult RunsCsvSchema::parse(const std::string& line, const std::string& where) const {
  const std::vector<std::string> given = split_csv_line(line, where);
  if (given.size() != today_index_.size())
    throw std::runtime_error(where + ": expected " + std::to_string(today_index_.size()) + " columns, found " +
                             std::to_string(given.size()));
  // The line in today's columns; a column the file has not is empty (an absent start coordinate
  // or metric), as its identity columns are not (of_header saw to it).
  std::vector<std::string> f(today_columns().size());
  for (std::size_t i = 0; i < given.size(); ++i)
    if (today_index_[i] >= 0) f[static_cast<std::size_t>(today_index_[i])] = given[i];
  for (const auto& [index, value] : implied_) f[static_cast<std::size_t>(index)] = value;
  RunResult r;
  r.key = RunKey{f[0], f[1], f[2], f[3], parse_number<int>(f[4], where, "query"), parse_number<int>(f[5], where, "trial")};
  for (std::size_t i = 0; i < 4; ++i)
    if (f[i].empty()) throw std::runtime_error(where + ": an empty task, variant, planner or sampler");
  r.seed = parse_number<std::uint64_t>(f[6], where, "seed");
  std::size_t k = kKeyColumns;
  for (std::size_t i = 0; i < kStartColumns.size(); ++i, ++k) {
    if (f[k].empty()) continue;
    if (static_cast<int>(i) != r.dim) throw std::runtime_error(where + ": a start coordinate is missing");
    r.start[i] = parse_number<double>(f[k], where, "start_" + kStartColumns[i]);
    ++r.dim;
  }
  for (const RunMetricSpec& m : run_metrics()) r.metrics.push_back(parse_metric(m, f[k++], where));
  if (std::isnan(r.metric("success"))) throw std::runtime_error(where + ": success must be 0 or 1");
  return r;
}

RunResult parse_csv_line(const std::string& line, const std::string& where) { return RunsCsvSchema::today().parse(line, where); }

namespace {

// The header and the lines after it, each without its line break (LF or CRLF, as read_csv accepts).
std::pair<RunsCsvSchema, std::istringstream> open_runs_csv(const std::string& path) {
  std::istringstream in(read_text_file_or_throw(path));
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": line 1: no header (the file is empty)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return {RunsCsvSchema::of_header(line, path + ": line 1"), std::move(in)};
}

}  // namespace

RunsCsvSchema read_runs_csv_schema(const std::string& path) { return open_runs_csv(path).first; }

std::vector<RunResult> read_runs_csv(const std::string& path) {
  auto [schema, in] = open_runs_csv(path);
  std::vector<RunResult> rows;
  std::string line;
  for (int n = 2; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    rows.push_back(schema.parse(line, path + ": line " + std::to_string(n)));
  }
  return rows;
}

}  // namespace rrtbench::cli
