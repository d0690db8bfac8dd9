#include "runner/paper_files.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>

#include "core/run_metrics/run_metric.h"
#include "runner/csv.h"
#include "runner/engine/planners.h"

namespace rrtbench::cli {
namespace {

// The paper reports these, in this order.
const std::vector<std::string> kPaperMetrics = {"tree_density", "connectivity", "path_vertices",
                                                "path_m", "success_rate"};

}  // namespace

double parse_csv_number(const std::string& text, const std::string& where, const std::string& column) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    throw std::runtime_error(where + ": column " + column + ": \"" + text + "\" is not a number");
  return v;
}

int parse_csv_task(const std::string& text, const std::string& where) {
  int v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || v < 1)
    throw std::runtime_error(where + ": column task: \"" + text + "\" is not a task number");
  return v;
}

std::string paper_task_name(int task) { return "task" + std::to_string(task); }

int paper_task_number(const std::string& name) {
  if (name.size() <= 4 || name.rfind("task", 0) != 0 || !std::isdigit(static_cast<unsigned char>(name[4])))
    return 0;
  int n = 0;
  const auto [end, ec] = std::from_chars(name.data() + 4, name.data() + name.size(), n);
  return ec == std::errc() && end == name.data() + name.size() ? n : 0;
}

std::vector<PaperCell> read_paper_tables(const std::string& paper_dir) {
  std::vector<PaperCell> cells;
  std::set<std::pair<int, std::string>> seen;
  for (const char* name : {"table2.csv", "table3.csv", "table4.csv"}) {
    const CsvFile f = read_csv(paper_dir + "/" + name);
    const int c_task = f.column("task"), c_sampler = f.column("sampler");
    std::vector<int> c_metric;
    for (const std::string& m : kPaperMetrics) {
      if (!table_metric(m)) throw std::logic_error("the run metrics do not tabulate " + m);
      c_metric.push_back(f.column(m));
    }
    for (std::size_t i = 0; i < f.rows.size(); ++i) {
      const int task = parse_csv_task(f.rows[i][c_task], f.where(i));
      const std::string& sampler = f.rows[i][c_sampler];
      if (!seen.emplace(task, sampler).second)
        throw std::runtime_error(f.where(i) + ": task " + std::to_string(task) + " " + sampler +
                                 " appears twice in the paper's tables");
      for (std::size_t m = 0; m < kPaperMetrics.size(); ++m) {
        const std::string& text = f.rows[i][c_metric[m]];
        if (text.empty()) continue;
        cells.push_back({task, sampler, kPaperMetrics[m], parse_csv_number(text, f.where(i), kPaperMetrics[m])});
      }
    }
  }
  return cells;
}

std::vector<Claim> read_claims(const std::string& path) {
  const CsvFile f = read_csv(path);
  const int c_id = f.column("id"), c_desc = f.column("description"), c_task = f.column("task"),
            c_metric = f.column("metric"), c_a = f.column("sampler_a"), c_b = f.column("sampler_b"),
            c_dir = f.column("direction"), c_planner = f.column("planner", false);
  std::vector<Claim> claims;
  std::set<std::string> ids;
  for (std::size_t i = 0; i < f.rows.size(); ++i) {
    const auto& r = f.rows[i];
    Claim c{r[c_id], r[c_desc], parse_csv_task(r[c_task], f.where(i)), r[c_metric], r[c_a], r[c_b], '>', "rrt"};
    if (c_planner >= 0 && !r[c_planner].empty()) c.planner = r[c_planner];
    if (c.id.empty()) throw std::runtime_error(f.where(i) + ": empty id");
    if (!ids.insert(c.id).second) throw std::runtime_error(f.where(i) + ": id \"" + c.id + "\" repeated");
    if (!table_metric(c.metric))
      throw std::runtime_error(f.where(i) + ": unknown metric \"" + c.metric + "\"");
    if (!registered_planners().count(c.planner))
      throw std::runtime_error(f.where(i) + ": unknown planner \"" + c.planner + "\"");
    if (r[c_dir] != ">" && r[c_dir] != "<")
      throw std::runtime_error(f.where(i) + ": direction must be > or <, not \"" + r[c_dir] + "\"");
    if (c.sampler_a.empty() || c.sampler_b.empty() || c.sampler_a == c.sampler_b)
      throw std::runtime_error(f.where(i) + ": a claim compares two different samplers");
    c.direction = r[c_dir][0];
    claims.push_back(std::move(c));
  }
  return claims;
}

}  // namespace rrtbench::cli
