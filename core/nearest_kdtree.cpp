#include "core/nearest_kdtree.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rrtbench {
namespace {
// Rounding in the bound must never prune a vertex the scan would pick.
constexpr double kBoundSlack = 1.0 - 1e-12;
}  // namespace

NearestKdTree::NearestKdTree(const Metric& metric, int capacity) : metric_(metric) {
  if (capacity < 1) throw std::invalid_argument("NearestKdTree: capacity must be >= 1");
  for (int k = 0; k < metric_.position_count; ++k) in_position_[metric_.position_dims[k]] = true;
  for (int i = 0; i < metric_.dim; ++i)
    axis_weight_[i] = metric_.term_weight[i] +
                      (in_position_[i] ? metric_.position_factor() : 0.0);
  // A split leaves kBucket / 2 states in each half, so there are at most
  // capacity / (kBucket / 2) + 1 leaves and twice as many nodes.
  const int max_leaves = capacity / (kBucket / 2) + 2;
  nodes_.reserve(static_cast<std::size_t>(2 * max_leaves));
  slots_.resize(static_cast<std::size_t>(max_leaves) * kBucket);
  columns_.assign(static_cast<std::size_t>(max_leaves) * kBucket * std::max(metric_.dim, 1), 0.0);
  stack_.reserve(static_cast<std::size_t>(2 * max_leaves));
  clear();
}

void NearestKdTree::clear() {
  nodes_.clear();
  nodes_.push_back(Node{});
  blocks_ = 1;
  size_ = 0;
  stored_angles_within_pi_ = true;
}

bool NearestKdTree::angles_within_pi(const State& s) const {
  for (int i = 0; i < metric_.dim; ++i)
    if (metric_.is_angle[i] && !(std::fabs(s[i]) <= std::numbers::pi)) return false;
  return true;
}

void NearestKdTree::write_columns(int block, int slot, const State& s) {
  double* rows = &columns_[static_cast<std::size_t>(block) * metric_.dim * kBucket];
  for (int i = 0; i < metric_.dim; ++i) rows[i * kBucket + slot] = s[i];
}

void NearestKdTree::leaf_distances(int block, const State& q, double* out) const {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  const double* rows = &columns_[static_cast<std::size_t>(block) * metric_.dim * kBucket];
  double sq[kBucket] = {};
  for (int k = 0; k < metric_.position_count; ++k) {
    const int i = metric_.position_dims[k];
    const double* c = rows + i * kBucket;
    const double qi = q[i];
    for (int j = 0; j < kBucket; ++j) {
      const double d = c[j] - qi;
      sq[j] += d * d;
    }
  }
  const double factor = metric_.position_factor();
  for (int j = 0; j < kBucket; ++j) out[j] = factor * std::sqrt(sq[j]);
  for (int i = 0; i < metric_.dim; ++i) {
    const double w = metric_.term_weight[i];
    if (w == 0.0) continue;
    const double* c = rows + i * kBucket;
    const double qi = q[i];
    if (metric_.is_angle[i]) {
      for (int j = 0; j < kBucket; ++j) {
        const double d = std::fabs(c[j] - qi), other = two_pi - d;
        out[j] += w * (other < d ? other : d);  // angle_distance without its fmod: |d| <= 2 pi
      }
    } else {
      for (int j = 0; j < kBucket; ++j) out[j] += w * std::fabs(c[j] - qi);
    }
  }
}

void NearestKdTree::grow_box(Node& node, const State& s) const {
  for (int i = 0; i < metric_.dim; ++i) {
    node.lo[i] = std::min(node.lo[i], s[i]);
    node.hi[i] = std::max(node.hi[i], s[i]);
  }
}

void NearestKdTree::insert(const State& raw) {
  State s = raw;
  for (int i = 0; i < metric_.dim; ++i)
    if (metric_.is_angle[i]) s[i] = wrap_angle(s[i]);
  int n = 0;
  if (size_ == 0) {
    nodes_[0].lo = s;
    nodes_[0].hi = s;
  }
  while (true) {
    Node& node = nodes_[n];
    grow_box(node, s);
    if (node.left < 0) break;
    n = s[node.split_dim] < node.split_value ? node.left : node.right;
  }
  if (nodes_[n].count == kBucket) {
    split(n);
    Node& node = nodes_[n];
    n = s[node.split_dim] < node.split_value ? node.left : node.right;
    grow_box(nodes_[n], s);
  }
  Node& leaf = nodes_[n];
  write_columns(leaf.block, leaf.count, raw);
  slots_[static_cast<std::size_t>(leaf.block) * kBucket + leaf.count++] = Slot{raw, size_++};
  if (!angles_within_pi(raw)) stored_angles_within_pi_ = false;
}

// Splits a full leaf in two halves along the coordinate of widest weighted extent. Halving by
// rank (not by value) always makes progress, even when states coincide.
void NearestKdTree::split(int leaf) {
  Slot* slots = &slots_[static_cast<std::size_t>(nodes_[leaf].block) * kBucket];
  int dim = 0;
  double widest = -1.0;
  for (int i = 0; i < metric_.dim; ++i) {
    const double extent = (nodes_[leaf].hi[i] - nodes_[leaf].lo[i]) * axis_weight_[i];
    if (extent > widest) {
      widest = extent;
      dim = i;
    }
  }
  auto key = [&](const Slot& a) {
    return metric_.is_angle[dim] ? wrap_angle(a.state[dim]) : a.state[dim];
  };
  std::sort(slots, slots + kBucket, [&](const Slot& a, const Slot& b) { return key(a) < key(b); });
  constexpr int half = kBucket / 2;
  Node left, right;
  left.block = nodes_[leaf].block;
  right.block = blocks_++;
  Slot* right_slots = &slots_[static_cast<std::size_t>(right.block) * kBucket];
  for (int k = 0; k < half; ++k) right_slots[k] = slots[half + k];
  for (int k = 0; k < half; ++k) {
    write_columns(left.block, k, slots[k].state);
    write_columns(right.block, k, right_slots[k].state);
  }
  left.count = right.count = half;
  for (Node* child : {&left, &right}) {
    const Slot* cs = &slots_[static_cast<std::size_t>(child->block) * kBucket];
    State first = cs[0].state;
    for (int i = 0; i < metric_.dim; ++i)
      if (metric_.is_angle[i]) first[i] = wrap_angle(first[i]);
    child->lo = child->hi = first;
    for (int k = 1; k < half; ++k) {
      State st = cs[k].state;
      for (int i = 0; i < metric_.dim; ++i)
        if (metric_.is_angle[i]) st[i] = wrap_angle(st[i]);
      grow_box(*child, st);
    }
  }
  Node& parent = nodes_[leaf];
  parent.split_dim = dim;
  parent.split_value = key(right_slots[0]);
  parent.count = 0;
  parent.left = static_cast<int>(nodes_.size());
  parent.right = parent.left + 1;
  nodes_.push_back(left);  // within the reserved capacity: `parent` stays valid
  nodes_.push_back(right);
}

double NearestKdTree::box_bound(const Node& node, const State& q) const {
  double sq = 0.0, linear = 0.0;
  for (int i = 0; i < metric_.dim; ++i) {
    double gap;
    if (metric_.is_angle[i]) {
      // q and the interval lie in [-pi, pi): outside it, the gap is the shorter way round.
      constexpr double two_pi = 2.0 * std::numbers::pi;
      if (q[i] < node.lo[i])
        gap = std::min(node.lo[i] - q[i], q[i] + two_pi - node.hi[i]);
      else if (q[i] > node.hi[i])
        gap = std::min(q[i] - node.hi[i], node.lo[i] + two_pi - q[i]);
      else
        gap = 0.0;
    } else {
      gap = q[i] < node.lo[i] ? node.lo[i] - q[i] : (q[i] > node.hi[i] ? q[i] - node.hi[i] : 0.0);
    }
    if (in_position_[i]) sq += gap * gap;
    linear += metric_.term_weight[i] * gap;
  }
  return metric_.position_factor() * std::sqrt(sq) + linear;
}

int NearestKdTree::nearest(const State& raw) const {
  State q = raw;
  for (int i = 0; i < metric_.dim; ++i)
    if (metric_.is_angle[i]) q[i] = wrap_angle(q[i]);
  double best = INFINITY;
  int best_id = -1;
  const bool columns = stored_angles_within_pi_ && angles_within_pi(raw);
  double d[kBucket];
  stack_.clear();
  stack_.emplace_back(0, 0.0);
  while (!stack_.empty()) {
    const auto [n, bound] = stack_.back();
    stack_.pop_back();
    if (bound * kBoundSlack > best) continue;
    const Node& node = nodes_[n];
    if (node.left < 0) {
      const Slot* slots = &slots_[static_cast<std::size_t>(node.block) * kBucket];
      if (columns) {
        leaf_distances(node.block, raw, d);
      } else {
        for (int k = 0; k < node.count; ++k) d[k] = metric_(slots[k].state, raw);
      }
      for (int k = 0; k < node.count; ++k) {
        if (d[k] < best || (d[k] == best && slots[k].id < best_id)) {
          best = d[k];
          best_id = slots[k].id;
        }
      }
      continue;
    }
    const double bl = box_bound(nodes_[node.left], q), br = box_bound(nodes_[node.right], q);
    // The nearer child goes on top of the stack, so it is searched first.
    if (bl <= br) {
      stack_.emplace_back(node.right, br);
      stack_.emplace_back(node.left, bl);
    } else {
      stack_.emplace_back(node.left, bl);
      stack_.emplace_back(node.right, br);
    }
  }
  // Only a metric that is not finite against every vertex (a query of NaN or inf) leaves no best.
  if (best_id < 0) throw std::domain_error("nearest vertex: the metric is not finite between the query and any vertex");
  return best_id;
}

}  // namespace rrtbench
