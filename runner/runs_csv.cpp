#include "runner/runs_csv.h"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <tuple>

namespace rrtbench::cli {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (true) {
    const auto comma = line.find(',', begin);
    out.push_back(line.substr(begin, comma - begin));
    if (comma == std::string::npos) return out;
    begin = comma + 1;
  }
}

template <class T>
T parse(const std::string& text, const std::string& where, const char* column) {
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    throw std::runtime_error(where + ": column " + column + ": \"" + text + "\" is not a number");
  return v;
}

}  // namespace

RunRow make_run_row(const std::string& task, const std::string& sampler, int query, int trial,
                    std::uint64_t seed, int dim, const State& start, const PlanResult& r) {
  return RunRow{task,
                sampler,
                query,
                trial,
                seed,
                dim,
                start,
                r.success,
                r.iterations,
                r.tree_vertices,
                r.added_vertices,
                r.connectivity,
                r.path_vertices,
                r.path_length_m,
                r.collision_checks,
                r.time_s};
}

std::string runs_csv_header() {
  std::string h = "task,sampler,query,trial,seed";
  for (const auto& c : kStartColumns) h += ",start_" + c;
  h += ",success,iterations,tree_vertices,added_vertices,connectivity,path_vertices,path_length_m,"
       "collision_checks,time_s\n";
  return h;
}

std::string to_csv_line_without_time(const RunRow& r) {
  std::string s = r.task;
  auto field = [&s](const std::string& v) {
    s += ',';
    s += v;
  };
  field(r.sampler);
  field(std::to_string(r.query));
  field(std::to_string(r.trial));
  field(std::to_string(r.seed));
  for (int i = 0; i < static_cast<int>(kStartColumns.size()); ++i) field(i < r.dim ? number(r.start[i]) : "");
  field(r.success ? "1" : "0");
  field(std::to_string(r.iterations));
  field(std::to_string(r.tree_vertices));
  field(std::to_string(r.added_vertices));
  field(number(r.connectivity));
  field(std::to_string(r.path_vertices));
  field(number(r.path_length_m));
  field(std::to_string(r.collision_checks));
  return s;
}

std::string to_csv_line(const RunRow& r) {
  std::string s = to_csv_line_without_time(r);
  s += ',';
  s += number(r.time_s);
  s += '\n';
  return s;
}

RunRow parse_csv_line(const std::string& line, const std::string& where) {
  const std::vector<std::string> f = split(line);
  const std::size_t expected = 5 + kStartColumns.size() + 9;
  if (f.size() != expected)
    throw std::runtime_error(where + ": expected " + std::to_string(expected) + " columns, found " +
                             std::to_string(f.size()));
  RunRow r;
  r.task = f[0];
  r.sampler = f[1];
  r.query = parse<int>(f[2], where, "query");
  r.trial = parse<int>(f[3], where, "trial");
  r.seed = parse<std::uint64_t>(f[4], where, "seed");
  std::size_t k = 5;
  r.dim = 0;
  for (std::size_t i = 0; i < kStartColumns.size(); ++i, ++k) {
    if (f[k].empty()) continue;
    if (static_cast<int>(i) != r.dim) throw std::runtime_error(where + ": a start coordinate is missing");
    r.start[i] = parse<double>(f[k], where, "start");
    ++r.dim;
  }
  const std::string& success = f[k++];
  if (success != "0" && success != "1") throw std::runtime_error(where + ": success must be 0 or 1");
  r.success = success == "1";
  r.iterations = parse<int>(f[k++], where, "iterations");
  r.tree_vertices = parse<int>(f[k++], where, "tree_vertices");
  r.added_vertices = parse<int>(f[k++], where, "added_vertices");
  r.connectivity = parse<double>(f[k++], where, "connectivity");
  r.path_vertices = parse<int>(f[k++], where, "path_vertices");
  r.path_length_m = parse<double>(f[k++], where, "path_length_m");
  r.collision_checks = parse<std::int64_t>(f[k++], where, "collision_checks");
  r.time_s = parse<double>(f[k++], where, "time_s");
  return r;
}

std::vector<RunRow> read_runs_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  std::string line;
  if (!std::getline(in, line) || line + "\n" != runs_csv_header())
    throw std::runtime_error(path + ": line 1: not a runs.csv header");
  std::vector<RunRow> rows;
  for (int n = 2; std::getline(in, line); ++n) rows.push_back(parse_csv_line(line, path + ": line " + std::to_string(n)));
  return rows;
}

bool run_order(const RunRow& a, const RunRow& b) {
  return std::tie(a.task, a.sampler, a.query, a.trial) < std::tie(b.task, b.sampler, b.query, b.trial);
}

}  // namespace rrtbench::cli
