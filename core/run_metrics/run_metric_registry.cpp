#include <stdexcept>

#include "core/run_metrics/run_metric.h"

namespace rrtbench {

// One function per metric, each in the file of its name.
RunMetricSpec success_metric();                   // outcome_metrics.cpp
RunMetricSpec iterations_metric();                // outcome_metrics.cpp
RunMetricSpec tree_vertices_metric();             // tree_metrics.cpp
RunMetricSpec added_vertices_metric();            // tree_metrics.cpp
RunMetricSpec connectivity_metric();              // tree_metrics.cpp
RunMetricSpec path_vertices_metric();             // path_metrics.cpp
RunMetricSpec path_length_metric();               // path_metrics.cpp
RunMetricSpec collision_checks_metric();          // outcome_metrics.cpp
RunMetricSpec first_solution_iteration_metric();  // first_solution.cpp
RunMetricSpec first_path_length_metric();         // first_solution.cpp
RunMetricSpec best_cost_metric();                 // best_cost.cpp
RunMetricSpec time_metric();                      // outcome_metrics.cpp

const std::vector<RunMetricSpec>& run_metrics() {
  static const std::vector<RunMetricSpec> metrics = {
      success_metric(),
      iterations_metric(),
      tree_vertices_metric(),
      added_vertices_metric(),
      connectivity_metric(),
      path_vertices_metric(),
      path_length_metric(),
      collision_checks_metric(),
      first_solution_iteration_metric(),
      first_path_length_metric(),
      best_cost_metric(),
      time_metric(),
  };
  return metrics;
}

MetricValues compute_run_metrics(const Problem& problem, const Tree& tree,
                                 const PlanOutcome& outcome) {
  const RunView view{problem, tree, outcome};
  MetricValues values;
  values.reserve(run_metrics().size());
  for (const RunMetricSpec& m : run_metrics()) values.push_back(m.compute(view));
  return values;
}

int run_metric_index(std::string_view column) {
  const auto& metrics = run_metrics();
  for (std::size_t i = 0; i < metrics.size(); ++i)
    if (metrics[i].column == column) return static_cast<int>(i);
  throw std::invalid_argument("unknown run metric \"" + std::string(column) + "\"");
}

const RunMetricSpec* table_metric(std::string_view table_name) {
  if (table_name.empty()) return nullptr;
  for (const RunMetricSpec& m : run_metrics())
    if (m.table_name == table_name) return &m;
  return nullptr;
}

std::vector<std::string> table_metric_names() {
  std::vector<std::string> names;
  for (const RunMetricSpec& m : run_metrics())
    if (!m.table_name.empty()) names.push_back(m.table_name);
  return names;
}

double metric_value(const MetricValues& values, std::string_view column) {
  return values.at(static_cast<std::size_t>(run_metric_index(column)));
}

}  // namespace rrtbench
