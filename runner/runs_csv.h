#pragma once
// runs.csv: one row per run of an experiment, the unit `reproduce` writes and `table` reads, and
// the journal's line format. Columns: the run's identity (task, variant, planner, sampler,
// query, trial), seed, start_<coordinate> for the union of the models' coordinates (x_m, y_m,
// theta_rad, vx_mps, vy_mps, r_radps; empty where a model has fewer), then one column per run
// metric in the registry's order (core/run_metrics/run_metric.h; the timing ones last). Numbers
// are written to round-trip exactly, so a row's seed and start replay the run with `rrtbench plan`.
#include <cstdint>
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
/// One line, with its newline.
std::string to_csv_line(const RunResult& row);
/// The same without the timing metrics: what must not change between runs of the same plan.
std::string to_csv_line_without_time(const RunResult& row);
/// Parses a line written by to_csv_line; throws std::runtime_error naming `where` otherwise.
RunResult parse_csv_line(const std::string& line, const std::string& where);
/// Reads a whole runs.csv (header checked); throws std::runtime_error naming the file and line.
std::vector<RunResult> read_runs_csv(const std::string& path);

}  // namespace rrtbench::cli
