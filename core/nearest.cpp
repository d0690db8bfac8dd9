#include "core/nearest.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rrtbench {
namespace {
// Rounding in the bound must never prune a vertex the scan would pick.
constexpr double kBoundSlack = 1.0 - 1e-12;
}  // namespace

NearestGrid::NearestGrid(const Metric& metric, const StateSpace& space, int capacity,
                         NearestGridParams params)
    : metric_(metric) {
  if (space.dim < 2 || capacity < 1) throw std::invalid_argument("NearestGrid: bad arguments");
  has_angle_ = space.dim >= 3 && space.is_angle[2];
  const double wx = space.upper[0] - space.lower[0], wy = space.upper[1] - space.lower[1];
  n_[2] = has_angle_ ? (params.cells_angle > 0 ? params.cells_angle : 8) : 1;
  if (params.cells_x > 0 && params.cells_y > 0) {
    n_[0] = params.cells_x;
    n_[1] = params.cells_y;
  } else {
    // About four vertices per (x, y) cell at full capacity, square cells.
    const double cells = std::max(1.0, capacity / 4.0);
    const double side = std::sqrt(wx * wy / cells);
    n_[0] = std::clamp(static_cast<int>(std::ceil(wx / side)), 1, 1024);
    n_[1] = std::clamp(static_cast<int>(std::ceil(wy / side)), 1, 1024);
  }
  origin_[0] = space.lower[0];
  origin_[1] = space.lower[1];
  origin_[2] = -std::numbers::pi;
  size_[0] = wx / n_[0];
  size_[1] = wy / n_[1];
  size_[2] = 2.0 * std::numbers::pi / n_[2];
  const double pw = metric_.position_weight / metric_.position_scale;
  for (int a = 0; a < 3; ++a) {
    in_position_[a] = false;
    for (int k = 0; k < metric_.position_count; ++k)
      if (metric_.position_dims[k] == a) in_position_[a] = true;
    axis_weight_[a] = (a < metric_.dim ? metric_.term_weight[a] : 0.0) + (in_position_[a] ? pw : 0.0);
  }
  if (!has_angle_) axis_weight_[2] = 0.0;
  ring_step_ = std::min(size_[0] * axis_weight_[0], size_[1] * axis_weight_[1]);
  head_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], -1);
  next_.reserve(static_cast<std::size_t>(capacity));
  states_.reserve(static_cast<std::size_t>(capacity));
}

void NearestGrid::clear() {
  std::fill(head_.begin(), head_.end(), -1);
  next_.clear();
  states_.clear();
}

int NearestGrid::axis_cell(int axis, double v) const {
  const double f = std::floor((v - origin_[axis]) / size_[axis]);
  if (!(f >= 0.0)) return 0;  // also catches NaN
  return f >= n_[axis] ? n_[axis] - 1 : static_cast<int>(f);
}

// Distance from v to the cell's interval along an axis. Edge cells extend to infinity so the
// bound holds for points outside the state bounds too.
double NearestGrid::axis_gap(int axis, int cell, double v) const {
  if (axis == 2) {
    if (!has_angle_ || n_[2] == 1) return 0.0;
    const double lo = origin_[2] + cell * size_[2], hi = lo + size_[2];
    const double w = wrap_angle(v);
    if (w >= lo && w <= hi) return 0.0;
    return std::min(angle_distance(w, lo), angle_distance(w, hi));
  }
  const double lo = cell == 0 ? -INFINITY : origin_[axis] + cell * size_[axis];
  const double hi = cell == n_[axis] - 1 ? INFINITY : origin_[axis] + (cell + 1) * size_[axis];
  return v < lo ? lo - v : (v > hi ? v - hi : 0.0);
}

double NearestGrid::cell_bound(const double gaps[3]) const {
  double sq = 0.0, linear = 0.0;
  const double pw = metric_.position_weight / metric_.position_scale;
  for (int a = 0; a < 3; ++a) {
    if (in_position_[a]) sq += gaps[a] * gaps[a];
    if (a < metric_.dim) linear += metric_.term_weight[a] * gaps[a];
  }
  return pw * std::sqrt(sq) + linear;
}

void NearestGrid::insert(const State& s) {
  const int id = size();
  const int cell =
      (axis_cell(0, s[0]) * n_[1] + axis_cell(1, s[1])) * n_[2] + (has_angle_ ? axis_cell(2, wrap_angle(s[2])) : 0);
  states_.push_back(s);
  next_.push_back(head_[cell]);
  head_[cell] = id;
}

int NearestGrid::nearest(const State& q) const {
  const int qx = axis_cell(0, q[0]), qy = axis_cell(1, q[1]);
  double best = INFINITY;
  int best_id = -1;
  double gaps[3];
  auto visit = [&](int cx, int cy) {
    gaps[0] = axis_gap(0, cx, q[0]);
    gaps[1] = axis_gap(1, cy, q[1]);
    const int base = (cx * n_[1] + cy) * n_[2];
    for (int k = 0; k < n_[2]; ++k) {
      int id = head_[base + k];
      if (id < 0) continue;
      gaps[2] = axis_gap(2, k, q[2]);
      if (cell_bound(gaps) * kBoundSlack > best) continue;
      for (; id >= 0; id = next_[id]) {
        const double d = metric_(states_[id], q);
        if (d < best || (d == best && id < best_id)) {
          best = d;
          best_id = id;
        }
      }
    }
  };
  for (int r = 0;; ++r) {
    if (r >= 1 && (r - 1) * ring_step_ * kBoundSlack > best) break;
    const int x0 = qx - r, x1 = qx + r, y0 = qy - r, y1 = qy + r;
    if (x0 < 0 && y0 < 0 && x1 >= n_[0] && y1 >= n_[1]) break;  // the ring left the grid
    if (r == 0) {
      visit(qx, qy);
      continue;
    }
    for (int cx = std::max(x0, 0); cx <= std::min(x1, n_[0] - 1); ++cx) {
      if (y0 >= 0) visit(cx, y0);
      if (y1 < n_[1]) visit(cx, y1);
    }
    for (int cy = std::max(y0 + 1, 0); cy <= std::min(y1 - 1, n_[1] - 1); ++cy) {
      if (x0 >= 0) visit(x0, cy);
      if (x1 < n_[0]) visit(x1, cy);
    }
  }
  return best_id;
}

}  // namespace rrtbench
