#include "runner/tables.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "runner/atomic_file.h"

namespace rrtbench::cli {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- CSV in and out -------------------------------------------------------------------------

struct CsvFile {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // the line number of each row, for messages

  int column(const std::string& name, bool required = true) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    if (required) throw std::runtime_error(path + ": line 1: no column \"" + name + "\"");
    return -1;
  }
  std::string where(std::size_t row) const { return path + ": line " + std::to_string(lines[row]); }
};

// One line of RFC 4180 CSV (quoted fields may hold commas and doubled quotes, not newlines).
std::vector<std::string> split_csv_line(const std::string& line, const std::string& where) {
  std::vector<std::string> out;
  std::string field;
  std::size_t i = 0;
  while (true) {
    field.clear();
    if (i < line.size() && line[i] == '"') {
      ++i;
      while (true) {
        if (i >= line.size()) throw std::runtime_error(where + ": unterminated quoted field");
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            field += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        field += line[i++];
      }
      if (i < line.size() && line[i] != ',')
        throw std::runtime_error(where + ": text after a quoted field");
    } else {
      while (i < line.size() && line[i] != ',') {
        if (line[i] == '"') throw std::runtime_error(where + ": a quote inside an unquoted field");
        field += line[i++];
      }
    }
    out.push_back(field);
    if (i >= line.size()) return out;
    ++i;  // the comma
  }
}

CsvFile read_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  CsvFile f;
  f.path = path;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = path + ": line " + std::to_string(n);
    if (n == 1) {
      f.header = split_csv_line(line, where);
      continue;
    }
    if (line.empty()) continue;
    auto fields = split_csv_line(line, where);
    if (fields.size() != f.header.size())
      throw std::runtime_error(where + ": expected " + std::to_string(f.header.size()) +
                               " columns, found " + std::to_string(fields.size()));
    f.rows.push_back(std::move(fields));
    f.lines.push_back(n);
  }
  if (f.header.empty()) throw std::runtime_error(path + ": empty file");
  return f;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string s;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) s += ',';
    s += csv_field(fields[i]);
  }
  s += '\n';
  return s;
}

std::string fmt(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string fixed4(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

double parse_number(const std::string& text, const std::string& where, const std::string& column) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    throw std::runtime_error(where + ": column " + column + ": \"" + text + "\" is not a number");
  return v;
}

int parse_task(const std::string& text, const std::string& where) {
  int v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || v < 1)
    throw std::runtime_error(where + ": column task: \"" + text + "\" is not a task number");
  return v;
}

// ---- ordering -------------------------------------------------------------------------------

// "task2" before "task10": a trailing number compares by value.
bool task_less(const std::string& a, const std::string& b) {
  auto split = [](const std::string& s) {
    std::size_t i = s.size();
    while (i > 0 && std::isdigit(static_cast<unsigned char>(s[i - 1]))) --i;
    std::string digits = s.substr(i);
    digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size()));
    return std::pair{s.substr(0, i), digits};
  };
  const auto [pa, na] = split(a);
  const auto [pb, nb] = split(b);
  if (pa != pb) return pa < pb;
  if (na.size() != nb.size()) return na.size() < nb.size();
  if (na != nb) return na < nb;
  return a < b;
}

int sampler_rank(const std::string& s) {
  const auto it = std::find(kPaperSamplerOrder.begin(), kPaperSamplerOrder.end(), s);
  return static_cast<int>(it - kPaperSamplerOrder.begin());
}

bool cell_less(const std::pair<std::string, std::string>& a,
               const std::pair<std::string, std::string>& b) {
  if (a.first != b.first) return task_less(a.first, b.first);
  const int ra = sampler_rank(a.second), rb = sampler_rank(b.second);
  if (ra != rb) return ra < rb;
  return a.second < b.second;
}

// ---- metrics --------------------------------------------------------------------------------

bool over_successes(const std::string& metric) {
  return metric == "path_vertices" || metric == "path_m";
}

double metric_value(const RunRow& r, const std::string& metric) {
  if (metric == "tree_density") return r.tree_vertices;
  if (metric == "connectivity") return r.connectivity;
  if (metric == "path_vertices") return r.path_vertices;
  if (metric == "path_m") return r.path_length_m;
  if (metric == "success_rate") return r.success ? 1.0 : 0.0;
  throw std::logic_error("unknown metric " + metric);
}

bool known_metric(const std::string& m) {
  return std::find(kTableMetrics.begin(), kTableMetrics.end(), m) != kTableMetrics.end();
}

using CellKey = std::pair<std::string, std::string>;  // (task, sampler)

struct CellSummary {
  int runs = 0;
  int successes = 0;
  std::map<std::string, Interval> metric;  // kTableMetrics -> estimate and 95% interval
};

std::map<CellKey, CellSummary> summarise(const std::vector<RunRow>& rows) {
  std::map<CellKey, std::vector<const RunRow*>> groups;
  for (const RunRow& r : rows) groups[{r.task, r.sampler}].push_back(&r);
  std::map<CellKey, CellSummary> out;
  for (const auto& [key, runs] : groups) {
    CellSummary s;
    s.runs = static_cast<int>(runs.size());
    for (const RunRow* r : runs) s.successes += r->success;
    for (const std::string& m : kTableMetrics) {
      if (m == "success_rate") {
        s.metric[m] = wilson_interval(s.successes, s.runs);
        continue;
      }
      std::vector<double> v;
      for (const RunRow* r : runs)
        if (!over_successes(m) || r->success) v.push_back(metric_value(*r, m));
      s.metric[m] = mean_interval(v);
    }
    out.emplace(key, std::move(s));
  }
  return out;
}

// Every run of a (task, query) must start from the same state, or queries cannot be paired.
void check_query_starts(const std::vector<RunRow>& rows) {
  std::map<std::pair<std::string, int>, const RunRow*> first;
  for (const RunRow& r : rows) {
    const auto [it, inserted] = first.emplace(std::pair{r.task, r.query}, &r);
    if (inserted) continue;
    const RunRow& f = *it->second;
    bool same = f.dim == r.dim;
    for (int i = 0; same && i < r.dim; ++i) same = f.start[i] == r.start[i];
    if (!same)
      throw std::runtime_error(r.task + " query " + std::to_string(r.query) + ": " + f.sampler +
                               " trial " + std::to_string(f.trial) + " and " + r.sampler + " trial " +
                               std::to_string(r.trial) +
                               " start from different states, so the samplers' queries cannot be paired");
  }
}

// ---- the four outputs -----------------------------------------------------------------------

const std::vector<std::string> kMeanMetrics = {"tree_density", "connectivity", "path_vertices", "path_m"};

std::string table_csv(const std::map<CellKey, CellSummary>& cells) {
  std::vector<std::string> header = {"task", "sampler", "runs"};
  for (const std::string& m : kMeanMetrics)
    for (const char* suffix : {"", "_ci_low", "_ci_high"}) header.push_back(m + suffix);
  for (const char* c : {"successes", "success_rate", "success_ci_low", "success_ci_high"})
    header.push_back(c);
  std::string out = csv_line(header);
  std::vector<CellKey> keys;
  for (const auto& [k, s] : cells) keys.push_back(k);
  std::sort(keys.begin(), keys.end(), cell_less);
  for (const CellKey& k : keys) {
    const CellSummary& s = cells.at(k);
    std::vector<std::string> f = {k.first, k.second, std::to_string(s.runs)};
    for (const std::string& m : kMeanMetrics) {
      const Interval& i = s.metric.at(m);
      f.insert(f.end(), {fmt(i.estimate), fmt(i.lower), fmt(i.upper)});
    }
    const Interval& p = s.metric.at("success_rate");
    f.insert(f.end(), {std::to_string(s.successes), fmt(p.estimate), fmt(p.lower), fmt(p.upper)});
    out += csv_line(f);
  }
  return out;
}

std::string comparison_csv(const std::vector<PaperCell>& paper,
                           const std::map<CellKey, CellSummary>& cells) {
  std::string out = csv_line({"task", "sampler", "metric", "paper", "ours", "ci_low", "ci_high",
                              "difference", "paper_in_ci"});
  for (const PaperCell& c : paper) {
    const std::string task = paper_task_name(c.task);
    std::vector<std::string> f = {task, c.sampler, c.metric, fmt(c.value)};
    const auto it = cells.find({task, c.sampler});
    const Interval ours = it == cells.end() ? Interval{kNaN, kNaN, kNaN} : it->second.metric.at(c.metric);
    if (std::isnan(ours.estimate)) {
      f.insert(f.end(), {"", "", "", "", ""});
    } else {
      const bool inside = ours.lower <= c.value && c.value <= ours.upper;
      f.insert(f.end(), {fmt(ours.estimate), fmt(ours.lower), fmt(ours.upper),
                         fmt(ours.estimate - c.value), inside ? "true" : "false"});
    }
    out += csv_line(f);
  }
  return out;
}

std::string claims_csv(const std::vector<Claim>& claims, const std::vector<PaperCell>& paper,
                       const std::vector<RunRow>& rows) {
  std::map<std::tuple<int, std::string, std::string>, double> paper_value;
  for (const PaperCell& c : paper) paper_value[{c.task, c.sampler, c.metric}] = c.value;
  std::string out = csv_line({"id", "task", "metric", "sampler_a", "direction", "sampler_b", "paper_a",
                              "paper_b", "paper_agrees", "n_queries", "estimate", "ci_low", "ci_high",
                              "verdict", "description"});
  for (const Claim& c : claims) {
    const auto a = paper_value.find({c.task, c.sampler_a, c.metric});
    const auto b = paper_value.find({c.task, c.sampler_b, c.metric});
    const bool both = a != paper_value.end() && b != paper_value.end();
    std::string agrees;
    if (both) agrees = (c.direction == '>' ? a->second > b->second : a->second < b->second) ? "true" : "false";
    const ClaimResult r = evaluate_claim(rows, c);
    out += csv_line({c.id, paper_task_name(c.task), c.metric, c.sampler_a, std::string(1, c.direction),
                     c.sampler_b, a == paper_value.end() ? "" : fmt(a->second),
                     b == paper_value.end() ? "" : fmt(b->second), agrees,
                     r.verdict == "not run" ? "" : std::to_string(r.n_queries), fmt(r.difference.estimate),
                     fmt(r.difference.lower), fmt(r.difference.upper), r.verdict, c.description});
  }
  return out;
}

std::string collection_csv(const std::string& table1_path, const std::vector<std::string>& files) {
  // The layout of scripts/collection_table.py, value for value (its csv module ends lines with
  // CRLF; these end with LF).
  const CsvFile t1 = read_csv(table1_path);
  const int c_task = t1.column("task"), c_rate = t1.column("success_rate"), c_m = t1.column("m");
  std::map<int, std::pair<std::string, std::string>> paper;  // task -> (success_rate, m) as printed
  for (std::size_t i = 0; i < t1.rows.size(); ++i) {
    const int task = parse_task(t1.rows[i][c_task], t1.where(i));
    parse_number(t1.rows[i][c_rate], t1.where(i), "success_rate");
    paper[task] = {t1.rows[i][c_rate], t1.rows[i][c_m]};
  }
  struct Row {
    std::string task, file;
    std::vector<std::string> fields;
  };
  std::vector<Row> rows;
  for (const std::string& path : files) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open file");
    std::stringstream text;
    text << in.rdbuf();
    std::vector<std::string> f;
    std::string name;
    try {
      const nlohmann::json d = nlohmann::json::parse(text.str());
      name = d.at("scenario").get<std::string>();
      const nlohmann::json& c = d.at("collection");
      const auto wilson = c.at("success_wilson95").get<std::vector<double>>();
      if (wilson.size() != 2) throw std::runtime_error("collection.success_wilson95 is not [low, high]");
      // "taskN" is paper task N; another scenario gets a row without the paper's figures.
      int number = 0;
      const bool digits = name.size() > 4 && name.rfind("task", 0) == 0 &&
                          std::from_chars(name.data() + 4, name.data() + name.size(), number).ptr ==
                              name.data() + name.size() &&
                          std::isdigit(static_cast<unsigned char>(name[4]));
      const auto p = digits ? paper.find(number) : paper.end();
      std::string paper_rate, paper_in_ci, paper_m;
      if (p != paper.end()) {
        const double rate = parse_number(p->second.first, table1_path, "success_rate");
        paper_rate = p->second.first;
        paper_in_ci = wilson[0] <= rate && rate <= wilson[1] ? "true" : "false";
        paper_m = p->second.second;
      }
      f = {digits ? std::to_string(number) : name,
           std::to_string(c.at("construction_queries").get<long long>()),
           std::to_string(c.at("tests").get<long long>()),
           std::to_string(c.at("successes").get<long long>()),
           std::to_string(c.at("runs").get<long long>()),
           fixed4(c.at("success_rate").get<double>()),
           fixed4(wilson[0]),
           fixed4(wilson[1]),
           paper_rate,
           paper_in_ci,
           std::to_string(d.at("m").get<long long>()),
           paper_m};
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(path + ": not a distribution file: " + e.what());
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(path + ": " + e.what());
    }
    for (const Row& r : rows)
      if (r.task == name)
        throw std::runtime_error("two distribution files for " + name + ": " + r.file + " and " + path);
    rows.push_back({name, path, std::move(f)});
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return task_less(a.task, b.task); });
  std::string out = csv_line({"task", "construction_queries", "tests", "successes", "runs", "success_rate",
                              "success_ci95_low", "success_ci95_high", "paper_success_rate", "paper_in_ci",
                              "m", "paper_m"});
  for (const Row& r : rows) out += csv_line(r.fields);
  return out;
}

}  // namespace

std::string paper_task_name(int task) { return "task" + std::to_string(task); }

std::vector<PaperCell> read_paper_tables(const std::string& paper_dir) {
  std::vector<PaperCell> cells;
  std::set<std::pair<int, std::string>> seen;
  for (const char* name : {"table2.csv", "table3.csv", "table4.csv"}) {
    const CsvFile f = read_csv(paper_dir + "/" + name);
    const int c_task = f.column("task"), c_sampler = f.column("sampler");
    std::vector<int> c_metric;
    for (const std::string& m : kTableMetrics) c_metric.push_back(f.column(m));
    for (std::size_t i = 0; i < f.rows.size(); ++i) {
      const int task = parse_task(f.rows[i][c_task], f.where(i));
      const std::string& sampler = f.rows[i][c_sampler];
      if (!seen.emplace(task, sampler).second)
        throw std::runtime_error(f.where(i) + ": task " + std::to_string(task) + " " + sampler +
                                 " appears twice in the paper's tables");
      for (std::size_t m = 0; m < kTableMetrics.size(); ++m) {
        const std::string& text = f.rows[i][c_metric[m]];
        if (text.empty()) continue;
        cells.push_back({task, sampler, kTableMetrics[m], parse_number(text, f.where(i), kTableMetrics[m])});
      }
    }
  }
  return cells;
}

std::vector<Claim> read_claims(const std::string& path) {
  const CsvFile f = read_csv(path);
  const int c_id = f.column("id"), c_desc = f.column("description"), c_task = f.column("task"),
            c_metric = f.column("metric"), c_a = f.column("sampler_a"), c_b = f.column("sampler_b"),
            c_dir = f.column("direction");
  std::vector<Claim> claims;
  std::set<std::string> ids;
  for (std::size_t i = 0; i < f.rows.size(); ++i) {
    const auto& r = f.rows[i];
    Claim c{r[c_id], r[c_desc], parse_task(r[c_task], f.where(i)), r[c_metric], r[c_a], r[c_b], '>'};
    if (c.id.empty()) throw std::runtime_error(f.where(i) + ": empty id");
    if (!ids.insert(c.id).second) throw std::runtime_error(f.where(i) + ": id \"" + c.id + "\" repeated");
    if (!known_metric(c.metric))
      throw std::runtime_error(f.where(i) + ": unknown metric \"" + c.metric + "\"");
    if (r[c_dir] != ">" && r[c_dir] != "<")
      throw std::runtime_error(f.where(i) + ": direction must be > or <, not \"" + r[c_dir] + "\"");
    if (c.sampler_a.empty() || c.sampler_b.empty() || c.sampler_a == c.sampler_b)
      throw std::runtime_error(f.where(i) + ": a claim compares two different samplers");
    c.direction = r[c_dir][0];
    claims.push_back(std::move(c));
  }
  return claims;
}

ClaimResult evaluate_claim(const std::vector<RunRow>& rows, const Claim& claim) {
  if (!known_metric(claim.metric)) throw std::invalid_argument("unknown metric " + claim.metric);
  const std::string task = paper_task_name(claim.task);
  std::map<int, std::vector<double>> a, b;  // query -> the metric of its (successful) trials
  for (const RunRow& r : rows) {
    if (r.task != task) continue;
    auto* side = r.sampler == claim.sampler_a ? &a : r.sampler == claim.sampler_b ? &b : nullptr;
    if (!side) continue;
    auto& values = (*side)[r.query];
    if (!over_successes(claim.metric) || r.success) values.push_back(metric_value(r, claim.metric));
  }
  ClaimResult out;
  out.difference = {kNaN, kNaN, kNaN};
  if (a.empty() || b.empty()) {
    out.verdict = "not run";
    return out;
  }
  auto mean = [](const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  std::vector<double> differences;
  for (const auto& [query, va] : a) {
    const auto it = b.find(query);
    if (it == b.end() || va.empty() || it->second.empty()) continue;
    differences.push_back(mean(va) - mean(it->second));
  }
  out.n_queries = static_cast<int>(differences.size());
  out.verdict = "inconclusive";
  if (differences.empty()) return out;
  out.difference = mean_interval(differences);
  if (differences.size() < 2) {  // one query: no interval
    out.difference.lower = out.difference.upper = kNaN;
    return out;
  }
  const bool above = out.difference.lower > 0.0, below = out.difference.upper < 0.0;
  if (claim.direction == '>')
    out.verdict = above ? "holds" : below ? "does not hold" : "inconclusive";
  else
    out.verdict = below ? "holds" : above ? "does not hold" : "inconclusive";
  return out;
}

void write_tables(const std::vector<RunRow>& rows, const std::string& paper_dir,
                  const std::vector<std::string>& distribution_files, const std::string& out_dir) {
  check_query_starts(rows);
  const std::vector<PaperCell> paper = read_paper_tables(paper_dir);
  const std::vector<Claim> claims = read_claims(paper_dir + "/claims.csv");
  const std::map<CellKey, CellSummary> cells = summarise(rows);
  // Everything is computed before the first file is written.
  const std::string table = table_csv(cells);
  const std::string comparison = comparison_csv(paper, cells);
  const std::string claim_table = claims_csv(claims, paper, rows);
  const std::string collection = collection_csv(paper_dir + "/table1.csv", distribution_files);
  write_file_atomically(out_dir + "/table.csv", table);
  write_file_atomically(out_dir + "/comparison.csv", comparison);
  write_file_atomically(out_dir + "/claims.csv", claim_table);
  write_file_atomically(out_dir + "/collection.csv", collection);
}

}  // namespace rrtbench::cli
