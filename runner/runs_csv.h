#pragma once
// runs.csv: one row per run of an experiment, the unit `reproduce` writes and `table` reads, and
// the journal's line format. Columns: the run's identity (task, variant, planner, sampler,
// query, trial), seed, start_<coordinate> for the union of the models' coordinates (x_m, y_m,
// theta_rad, vx_mps, vy_mps, r_radps; empty where a model has fewer), then one column per run
// metric in the registry's order (core/run_metrics/run_metric.h; the timing ones last). Numbers
// are written to round-trip exactly, so a row's seed and start replay the run with `rrtbench plan`.
#include <compare>
#include <cstdint>
#include <string>
#include <vector>

#include "core/run_metrics/run_metric.h"
#include "core/seeding.h"
#include "core/state.h"

namespace rrtbench::cli {

inline const std::vector<std::string> kStartColumns = {"x_m",    "y_m",    "theta_rad",
                                                       "vx_mps", "vy_mps", "r_radps"};

/// What a run is: every table, journal, shard and seed keys on this.
struct RunKey {
  std::string task;  // the scenario's name, e.g. "task1"
  std::string variant = std::string(kBaseVariant);
  std::string planner = std::string(kDefaultPlanner);  // the plan's name for it: its registry name unless configured
  std::string sampler;                                 // the same (runner/experiment_plan.h: ComponentConfig)
  int query = 0;
  int trial = 0;

  auto operator<=>(const RunKey&) const = default;
  /// "task1 base rrt uniform query 3 trial 2", for messages.
  std::string text() const;
  RunIdentity identity() const;
};

struct RunRow {
  RunKey key;
  std::uint64_t seed = 0;
  int dim = 0;  // coordinates in `start`
  State start{};
  MetricValues metrics;  // aligned with run_metrics()

  bool success() const;
  double metric(std::string_view column) const { return metric_value(metrics, column); }
};

/// No row is longer (identity names are at most kMaxNameLength, numbers at most 24 characters);
/// the plan-size limit in runner/experiment.h relies on it to keep runs.csv and the journal
/// readable (core/text_file.h's kMaxInputFileBytes).
inline constexpr std::size_t kMaxRunRowBytes = 1024;

std::string runs_csv_header();
/// One line, with its newline.
std::string to_csv_line(const RunRow& row);
/// The same without the timing metrics: what must not change between runs of the same plan.
std::string to_csv_line_without_time(const RunRow& row);
/// Parses a line written by to_csv_line; throws std::runtime_error naming `where` otherwise.
RunRow parse_csv_line(const std::string& line, const std::string& where);
/// Reads a whole runs.csv (header checked); throws std::runtime_error naming the file and line.
std::vector<RunRow> read_runs_csv(const std::string& path);

/// The order rows are written in: by RunKey.
inline bool run_order(const RunRow& a, const RunRow& b) { return a.key < b.key; }

}  // namespace rrtbench::cli
