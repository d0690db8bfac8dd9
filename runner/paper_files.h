#pragma once
// The paper's figures and claims as results/paper/ types them once.
//
// table2.csv (tasks 1-3), table3.csv (task 4), table4.csv (task 5): columns task,sampler and one
// per tabulated metric the paper reports (tree_density, connectivity, path_vertices, path_m,
// success_rate)[,notes]; an empty cell is a figure we do not compare against. table1.csv is the
// collection (Table 1). Paper task N is the scenario named "taskN".
//
// claims.csv: id,description,task,metric,sampler_a,sampler_b,direction[,planner] -- one
// comparative statement per row, "metric(sampler_a) direction metric(sampler_b)" on one task,
// direction ">" or "<", metric a table name of the run metrics, planner a planner registry name
// (absent or empty: "rrt", the paper's). transfer_claims.csv has the same columns.
#include <string>
#include <vector>

namespace rrtbench::cli {

/// The paper's sampler order, as the registry spells the names.
inline const std::vector<std::string> kPaperSamplerOrder = {"uniform", "goal-bias", "custom",
                                                            "custom-joint"};

struct PaperCell {
  int task = 0;
  std::string sampler;
  std::string metric;  // a table name
  double value = 0.0;
};

struct Claim {
  std::string id;
  std::string description;
  int task = 0;
  std::string metric;  // a table name of the run metrics
  std::string sampler_a;
  std::string sampler_b;
  char direction = '>';  // metric(a) direction metric(b)
  std::string planner = "rrt";
};

/// The paper's table cells with a value, in file order. Throws std::runtime_error
/// "FILE: line N: ..." on a malformed file.
std::vector<PaperCell> read_paper_tables(const std::string& paper_dir);
/// A claims file (format above); throws std::runtime_error on a malformed file, an unknown
/// metric, planner or direction, or a repeated id.
std::vector<Claim> read_claims(const std::string& path);

/// A finite number in a CSV cell; throws std::runtime_error "WHERE: column C: ..." otherwise.
double parse_csv_number(const std::string& text, const std::string& where, const std::string& column);
/// A task number (an integer >= 1) in a CSV cell; throws std::runtime_error otherwise.
int parse_csv_task(const std::string& text, const std::string& where);

/// The scenario name of paper task N: "taskN".
std::string paper_task_name(int task);
/// N for "taskN", or 0 for any other name.
int paper_task_number(const std::string& name);

}  // namespace rrtbench::cli
