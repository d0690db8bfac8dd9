#pragma once
// The task metric as one weighted form that writes both of the paper's metrics:
//   rho(a, b) = position_weight * sqrt(sum_{i in position_dims} (a_i - b_i)^2) / position_scale
//             + sum_i term_weight[i] * |a_i - b_i|        (angle coordinates: wrapped difference)
// Kinematic (eq. 2-4): position_dims {x, y}, position_scale = diagonal of the position bounds,
// term_weight[theta] = w2 / pi.
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/state.h"

namespace rrtbench {

/// Invariants: all weights >= 0 and finite, position_scale > 0, position_count <= dim.
struct Metric {
  int dim = 0;
  int position_count = 0;
  std::array<int, kMaxStateDim> position_dims{};
  double position_weight = 0.0;
  double position_scale = 1.0;
  State term_weight{};
  std::array<bool, kMaxStateDim> is_angle{};

  double operator()(const State& a, const State& b) const { return between(a, b); }

  /// position_weight / position_scale: the one factor on the Euclidean block, so code that
  /// evaluates the metric for many states at once can hoist it and still get the same doubles.
  double position_factor() const { return position_weight / position_scale; }

  /// out[j] = operator()(a[j], b) for j < n, the same doubles, computed for all j at once.
  void to_each(const State* a, int n, const State& b, double* out) const;

  /// For j < n, a lower bound on to_each's value for every state that differs from a state
  /// whose value is d[j] only in x and y (coordinates 0 and 1, neither an angle), each by at
  /// most position_error[j]; rounding included. NaN when there is none.
  void position_error_lower_bounds(const double* d, const double* position_error, int n, double* out) const;

  /// The metric between any two indexable coordinate sequences (State, or a peer library's
  /// double arrays): the same operations in the same order, so the same double.
  template <class A, class B>
  double between(const A& a, const B& b) const {
    double sq = 0.0;
    for (int k = 0; k < position_count; ++k) {
      const double d = a[position_dims[k]] - b[position_dims[k]];
      sq += d * d;
    }
    double rho = position_factor() * std::sqrt(sq);
    for (int i = 0; i < dim; ++i) {
      if (term_weight[i] == 0.0) continue;
      const double d = is_angle[i] ? angle_distance(a[i], b[i]) : std::fabs(a[i] - b[i]);
      rho += term_weight[i] * d;
    }
    return rho;
  }
};

using MetricParams = std::map<std::string, double>;

struct MetricSpec {
  std::string type;
  std::string description;
  std::vector<std::string> params;  // all required, each >= 0
  /// Throws std::invalid_argument when the state space does not suit the metric.
  std::function<Metric(const MetricParams&, const StateSpace&)> build;
};

/// The metric types a scenario may name.
std::map<std::string, MetricSpec> builtin_metrics();

}  // namespace rrtbench
