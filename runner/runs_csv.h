#pragma once
// runs.csv: one row per run of an experiment, the unit `reproduce` writes and `table` reads, and
// the journal's line format. Columns: the run's identity (task, variant, planner, sampler,
// query, trial), seed, start_<coordinate> for the union of the models' coordinates (x_m, y_m,
// theta_rad, vx_mps, vy_mps, r_radps; empty where a model has fewer), then one column per run
// metric in the registry's order (core/run_metrics/run_metric.h; the timing ones last). Numbers
// are written to round-trip exactly, so a row's seed and start replay the run with `rrtbench plan`.
// A metric cell is empty, and NaN in RunResult::metrics, where the run's metric was not recorded (a
// row read from an older version's file, which had no such column).
//
// Files are read by column name, in any order, so that every results directory rrtbench has
// written stays readable: runs_csv.cpp numbers each header rrtbench has written (the number is
// not in the file; a results directory records it as manifest.json's "runs_csv_version").
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "runner/engine/run_result.h"

namespace rrtbench::cli {

inline const std::vector<std::string> kStartColumns = {"x_m",    "y_m",    "theta_rad",
                                                       "vx_mps", "vy_mps", "r_radps"};

/// No row is longer (identity names are at most kMaxNameLength, numbers at most 24 characters);
/// the plan-size limit in runner/experiment.h relies on it to keep runs.csv and the journal
/// readable (core/text_file.h's kMaxInputFileBytes).
inline constexpr std::size_t kMaxRunRowBytes = 1024;

std::string runs_csv_header();
/// The version runs_csv_header() is (the newest known).
int runs_csv_version();

/// What a runs.csv header says: which known version it is, and which of today's columns each
/// of its columns is. A header is a known version when it has that version's columns (in any
/// order); otherwise it is "unknown" and must be a subset of today's columns.
class RunsCsvSchema {
 public:
  /// runs_csv_header()'s.
  static const RunsCsvSchema& today();
  /// The schema of a header line. Throws std::runtime_error naming `where` for a column that
  /// appears twice, a column no version has, and a missing identity column (task, variant,
  /// planner, sampler, query, trial, seed) or success, unless the version had none and implies
  /// its value (runs_csv.cpp's table). start_* and metric columns may be missing.
  static RunsCsvSchema of_header(const std::string& line, const std::string& where);
  /// The known version whose header has `columns` columns (a journal without a header), or none.
  static std::optional<RunsCsvSchema> of_column_count(std::size_t columns);

  /// The known version, or none ("unknown").
  std::optional<int> version() const { return version_; }
  /// "3", or "unknown".
  std::string version_text() const;
  std::size_t columns() const { return today_index_.size(); }
  /// Whether the columns are runs_csv_header()'s, in its order: rows to_csv_line writes match.
  bool is_today() const;
  /// One line of a file with this header; throws std::runtime_error naming `where`.
  RunResult parse(const std::string& line, const std::string& where) const;

 private:
  std::optional<int> version_;
  std::vector<int> today_index_;  // per column: its index among today's, or -1 for one no longer kept
  std::vector<std::pair<int, std::string>> implied_;  // (today's column, value) the version had no column for
};

/// One line, with its newline.
std::string to_csv_line(const RunResult& row);
/// The same without the timing metrics: what must not change between runs of the same plan.
std::string to_csv_line_without_time(const RunResult& row);
/// Parses a line of today's columns (RunsCsvSchema::today()); throws std::runtime_error naming `where`.
RunResult parse_csv_line(const std::string& line, const std::string& where);
/// Reads a whole runs.csv of any known version, or of an unknown subset of today's columns;
/// throws std::runtime_error naming the file and line.
std::vector<RunResult> read_runs_csv(const std::string& path);
/// The schema of a runs.csv's header line; throws as read_runs_csv does.
RunsCsvSchema read_runs_csv_schema(const std::string& path);


}  // namespace rrtbench::cli
