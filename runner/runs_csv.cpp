#include "runner/runs_csv.h"

#include <charconv>
#include <sstream>
#include <stdexcept>

#include "core/text_file.h"
#include "runner/csv.h"

namespace rrtbench::cli {
namespace {

constexpr std::size_t kKeyColumns = 7;  // task, variant, planner, sampler, query, trial, seed

template <class T>
T parse(const std::string& text, const std::string& where, const std::string& column) {
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    throw std::runtime_error(where + ": column " + column + ": \"" + text + "\" is not a number");
  return v;
}

std::string metric_text(const RunMetricSpec& m, double v) {
  switch (m.kind) {
    case MetricKind::kBoolean: return v != 0.0 ? "1" : "0";
    case MetricKind::kInteger: return std::to_string(static_cast<long long>(v));
    case MetricKind::kReal: return exact_number(v);
  }
  return "";
}

double parse_metric(const RunMetricSpec& m, const std::string& text, const std::string& where) {
  switch (m.kind) {
    case MetricKind::kBoolean:
      if (text != "0" && text != "1") throw std::runtime_error(where + ": " + m.column + " must be 0 or 1");
      return text == "1" ? 1.0 : 0.0;
    case MetricKind::kInteger: return static_cast<double>(parse<long long>(text, where, m.column));
    case MetricKind::kReal: return parse<double>(text, where, m.column);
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

RunResult parse_csv_line(const std::string& line, const std::string& where) {
  const std::vector<std::string> f = split_csv_line(line, where);
  const auto& metrics = run_metrics();
  const std::size_t expected = kKeyColumns + kStartColumns.size() + metrics.size();
  if (f.size() != expected)
    throw std::runtime_error(where + ": expected " + std::to_string(expected) + " columns, found " +
                             std::to_string(f.size()));
  RunResult r;
  r.key = RunKey{f[0], f[1], f[2], f[3], parse<int>(f[4], where, "query"), parse<int>(f[5], where, "trial")};
  for (std::size_t i = 0; i < 4; ++i)
    if (f[i].empty()) throw std::runtime_error(where + ": an empty task, variant, planner or sampler");
  r.seed = parse<std::uint64_t>(f[6], where, "seed");
  std::size_t k = kKeyColumns;
  for (std::size_t i = 0; i < kStartColumns.size(); ++i, ++k) {
    if (f[k].empty()) continue;
    if (static_cast<int>(i) != r.dim) throw std::runtime_error(where + ": a start coordinate is missing");
    r.start[i] = parse<double>(f[k], where, "start_" + kStartColumns[i]);
    ++r.dim;
  }
  for (const RunMetricSpec& m : metrics) r.metrics.push_back(parse_metric(m, f[k++], where));
  return r;
}

std::vector<RunResult> read_runs_csv(const std::string& path) {
  std::istringstream in(read_text_file_or_throw(path));
  std::string line;
  if (std::getline(in, line) && !line.empty() && line.back() == '\r') line.pop_back();  // CRLF, as read_csv accepts
  if (!in || line + "\n" != runs_csv_header())
    throw std::runtime_error(path + ": line 1: not this version's runs.csv header (expected " +
                             runs_csv_header().substr(0, runs_csv_header().size() - 1) + ")");
  std::vector<RunResult> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    rows.push_back(parse_csv_line(line, path + ": line " + std::to_string(n)));
  }
  return rows;
}

}  // namespace rrtbench::cli
