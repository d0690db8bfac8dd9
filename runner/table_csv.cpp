// table.csv and comparison.csv (runner/tables.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/run_metrics/summary.h"
#include "runner/csv.h"
#include "runner/tables.h"

namespace rrtbench::cli {
namespace {

// A cell's key: the run's key without query and trial.
RunKey cell_of(const RunKey& k) { return RunKey{k.task, k.variant, k.planner, k.sampler, 0, 0}; }

struct CellLess {
  bool operator()(const RunKey& a, const RunKey& b) const { return cell_less(a, b); }
};

std::map<RunKey, RunsSummary, CellLess> summarise_cells(const std::vector<RunResult>& rows) {
  std::map<RunKey, std::vector<const MetricValues*>, CellLess> groups;
  for (const RunResult& r : rows) groups[cell_of(r.key)].push_back(&r.metrics);
  std::map<RunKey, RunsSummary, CellLess> out;
  for (const auto& [key, runs] : groups) out.emplace(key, summarise_runs(runs));
  return out;
}

}  // namespace

std::string table_csv(const std::vector<RunResult>& rows) {
  std::vector<std::string> header = {"task", "variant", "planner", "sampler", "runs", "successes"};
  for (const RunMetricSpec& m : run_metrics())
    if (!m.table_name.empty())
      for (const char* suffix : {"", "_ci_low", "_ci_high"}) header.push_back(m.table_name + suffix);
  std::string out = csv_line(header);
  for (const auto& [k, s] : summarise_cells(rows)) {
    std::vector<std::string> f = {k.task, k.variant, k.planner, k.sampler, std::to_string(s.runs),
                                  std::to_string(s.successes)};
    const auto& metrics = run_metrics();
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      if (metrics[m].table_name.empty()) continue;
      const Interval& i = s.metric[m];
      f.insert(f.end(), {table_number(i.estimate), table_number(i.lower), table_number(i.upper)});
    }
    out += csv_line(f);
  }
  return out;
}

std::string comparison_csv(const std::vector<PaperCell>& paper, const std::vector<RunResult>& rows) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const auto cells = summarise_cells(rows);
  std::string out = csv_line({"task", "sampler", "metric", "paper", "ours", "ci_low", "ci_high",
                              "difference", "paper_in_ci"});
  for (const PaperCell& c : paper) {
    const std::string task = paper_task_name(c.task);
    std::vector<std::string> f = {task, c.sampler, c.metric, table_number(c.value)};
    // The paper planned with MSL's RRT on the scenario as written.
    const auto it = cells.find(RunKey{task, std::string(kBaseVariant), std::string(kDefaultPlanner), c.sampler, 0, 0});
    const Interval ours = it == cells.end()
                              ? Interval{kNaN, kNaN, kNaN}
                              : it->second.metric[static_cast<std::size_t>(run_metric_index(table_metric(c.metric)->column))];
    if (std::isnan(ours.estimate)) {
      f.insert(f.end(), {"", "", "", "", ""});
    } else {
      const bool inside = ours.lower <= c.value && c.value <= ours.upper;
      f.insert(f.end(), {table_number(ours.estimate), table_number(ours.lower), table_number(ours.upper),
                         table_number(ours.estimate - c.value), inside ? "true" : "false"});
    }
    out += csv_line(f);
  }
  return out;
}

}  // namespace rrtbench::cli
