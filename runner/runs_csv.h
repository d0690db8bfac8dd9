#pragma once
// runs.csv: one row per run of an experiment, the unit `reproduce` writes and `table` reads.
// Columns: task, sampler, query, trial, seed, start_<coordinate> for the union of the models'
// coordinates (x_m, y_m, theta_rad, vx_mps, vy_mps, r_radps; empty where a model has fewer),
// success (0/1), iterations, tree_vertices, added_vertices, connectivity, path_vertices,
// path_length_m, collision_checks, time_s. Numbers are written to round-trip exactly, so a
// row's seed and start replay the run with `rrtbench plan`.
#include <cstdint>
#include <string>
#include <vector>

#include "core/rrt.h"
#include "core/state.h"

namespace rrtbench::cli {

inline const std::vector<std::string> kStartColumns = {"x_m",    "y_m",    "theta_rad",
                                                       "vx_mps", "vy_mps", "r_radps"};

struct RunRow {
  std::string task;     // the scenario's name, e.g. "task1"
  std::string sampler;  // registry name, e.g. "custom-joint"
  int query = 0;
  int trial = 0;
  std::uint64_t seed = 0;
  int dim = 0;  // coordinates in `start`
  State start{};
  bool success = false;
  int iterations = 0;
  int tree_vertices = 0;
  int added_vertices = 0;
  double connectivity = 0.0;
  int path_vertices = 0;
  double path_length_m = 0.0;
  std::int64_t collision_checks = 0;
  double time_s = 0.0;
};

RunRow make_run_row(const std::string& task, const std::string& sampler, int query, int trial,
                    std::uint64_t seed, int dim, const State& start, const PlanResult& r);

std::string runs_csv_header();
/// One line, with its newline.
std::string to_csv_line(const RunRow& row);
/// The same without time_s: what must not change between runs of the same plan.
std::string to_csv_line_without_time(const RunRow& row);
/// Parses a line written by to_csv_line; throws std::runtime_error naming `where` otherwise.
RunRow parse_csv_line(const std::string& line, const std::string& where);
/// Reads a whole runs.csv (header checked); throws std::runtime_error naming the file and line.
std::vector<RunRow> read_runs_csv(const std::string& path);

/// The order rows are written in: task, sampler, query, trial.
bool run_order(const RunRow& a, const RunRow& b);

}  // namespace rrtbench::cli
