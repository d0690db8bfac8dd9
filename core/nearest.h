#pragma once
// Exact nearest vertex under a Metric. Contract (checked against a brute-force oracle in
// tests): nearest(q) returns exactly what a linear scan with strict '<' returns, i.e. the
// smallest metric value and, among equal values, the earliest inserted vertex (MSL's
// SelectNode).
#include <limits>
#include <vector>

#include "core/metric.h"

namespace rrtbench {

class LinearNearest {
 public:
  explicit LinearNearest(const Metric& metric, int capacity = 0) : metric_(metric) {
    states_.reserve(static_cast<std::size_t>(capacity));
  }
  void clear() { states_.clear(); }
  void insert(const State& s) { states_.push_back(s); }
  int size() const { return static_cast<int>(states_.size()); }
  /// Precondition: size() > 0.
  int nearest(const State& q) const {
    int best_id = 0;
    double best = metric_(states_[0], q);
    for (int i = 1; i < size(); ++i) {
      const double d = metric_(states_[i], q);
      if (d < best) {
        best = d;
        best_id = i;
      }
    }
    return best_id;
  }

 private:
  const Metric& metric_;
  std::vector<State> states_;
};

/// Cells per axis of the grid over (x, y, angle); 0 picks a size from the capacity.
struct NearestGridParams {
  int cells_x = 0;
  int cells_y = 0;
  int cells_angle = 0;
};

/// A uniform grid over the first two state coordinates and, when it is an angle, the third.
/// Cells are visited in rings of growing distance and skipped when a lower bound of the metric
/// over the cell exceeds the best distance found; the bound uses only the metric's terms on
/// the grid's coordinates, so any Metric is served exactly. Insertion and query allocate
/// nothing once constructed with enough capacity.
class NearestGrid {
 public:
  /// Preconditions: space.dim >= 2, capacity >= 1 (the most vertices ever inserted).
  NearestGrid(const Metric& metric, const StateSpace& space, int capacity,
              NearestGridParams params = {});
  void clear();
  void insert(const State& s);  // the vertex id is the insertion index
  int size() const { return static_cast<int>(states_.size()); }
  /// Precondition: size() > 0.
  int nearest(const State& q) const;

 private:
  int axis_cell(int axis, double v) const;
  double axis_gap(int axis, int cell, double v) const;
  double cell_bound(const double gaps[3]) const;

  const Metric& metric_;
  int n_[3];            // cells per axis (n_[2] == 1 when there is no angle axis)
  double origin_[3];    // lower edge of cell 0 per axis
  double size_[3];      // cell width per axis
  bool has_angle_;
  double axis_weight_[3];   // metric weight on a gap along each grid axis alone
  bool in_position_[3];     // whether the axis is part of the metric's Euclidean block
  double ring_step_;        // lower bound of the metric per ring of distance
  std::vector<int> head_;   // first vertex of each cell, -1 when empty
  std::vector<int> next_;   // next vertex in the same cell
  std::vector<State> states_;
};

}  // namespace rrtbench
