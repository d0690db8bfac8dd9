#pragma once
// Exact nearest vertex under any Metric through a bucket k-d tree grown by insertion.
// Contract (checked against LinearNearest in tests): nearest(q) returns exactly what a linear
// scan with strict '<' returns: the smallest metric value and, among equal values, the
// earliest inserted vertex (MSL's SelectNode).
//
// Every node keeps the tight bounding box of the states below it; a subtree is skipped when
// a lower bound of the metric over its box exceeds the best distance found. The bound is
// built from the metric's own terms (the Euclidean block and the weighted absolute terms,
// angles on the circle), so it holds for every Metric the scenario can express, and it is
// tested without a square root. A query descends to the leaf on its side of each split,
// leaving the other child on a stack with its gap; only children that can still hold the
// nearest are searched later.
//
// Leaves keep their states coordinate by coordinate (structure of arrays, the only copy of
// them) and in insertion order, so a leaf's distances are computed for all its slots at once,
// in vectorised clones for AVX-512, AVX2 and the baseline, and the first slot at the least
// distance is the leaf's earliest vertex. The builtin metrics' layouts (kinematic: the (x, y)
// block and a heading term; dynamic: six weighted terms) have scans of their own, compiled for
// their shape and, on a CPU with AVX-512, written out with its intrinsics (chosen when the
// tree is made). Each distance is computed with the operations of Metric::operator() in its
// order, so it is the same double on every machine and in every scan. That path needs angles
// within [-pi, pi] (then no fmod is needed); any other query or stored state goes through
// Metric::operator().
#include <array>
#include <cmath>
#include <vector>

#include "core/metric.h"

namespace rrtbench {

class NearestKdTree {
 public:
  /// How leaves are scanned: the fastest code this CPU runs, or only the compiled scans (the
  /// clone for this CPU of those built for AVX-512, AVX2 and the baseline), without the
  /// hand-written AVX-512 ones; so the tests check both on an AVX-512 machine. The same answers.
  enum class LeafScan { kFastest, kPortable };
  /// Preconditions: capacity >= 1 is the most vertices ever inserted (nothing allocates after
  /// construction while size() <= capacity).
  NearestKdTree(const Metric& metric, int capacity, LeafScan scan = LeafScan::kFastest);
  void clear();
  void insert(const State& s);  // the vertex id is the insertion index
  int size() const { return size_; }
  /// Precondition: size() > 0. Throws std::domain_error when the metric between q and every
  /// vertex is NaN or infinite (never returns -1).
  int nearest(const State& q) const;

  /// Slots per leaf, by the metric's number of coordinates. With leaf scans of about a
  /// nanosecond a slot (the vectorised filters), a shallower tree pays more than it costs: 128
  /// beat 64 on every task, and in six coordinates, where a query scans many leaves of a tree
  /// that splits each coordinate only a few times, 256 beat 128 (docs/PERFORMANCE.md).
  static constexpr int bucket_for(int dim) { return dim <= 3 ? 128 : 256; }
  static constexpr int kMaxBucket = 256;
  /// Relative margin by which a bound must exceed the best distance to prune: rounding in a
  /// bound must never prune a vertex the scan would pick.
  static constexpr double kBoundMargin = 1.0 + 1e-12;
  /// A leaf's nearest slot: the first at the least distance, or {inf, -1}.
  struct BlockBest {
    double distance = INFINITY;
    int slot = -1;
  };

 private:
  struct Node {
    State lo, hi;         // bounding box of the states in the subtree
    int left = -1;        // children, -1 for a leaf
    int right = -1;
    int split_dim = 0;    // internal nodes: states with s[split_dim] < split_value go left
    double split_value = 0.0;
    int block = 0;        // leaves: index of the node's block of bucket() slots
    int count = 0;        // leaves: slots in use
  };
  /// The least gap from q to a node's box along each coordinate, summed as the metric sums
  /// them: squares over the Euclidean block, weighted over the absolute terms.
  struct Gap {
    double squared = 0.0;
    double linear = 0.0;
  };
  struct Pending {
    int node;
    Gap gap;
  };
  template <int D>
  Gap box_gap(const Node& node, const State& q) const;
  /// nearest() for a metric of D coordinates.
  template <int D>
  int nearest_in(const State& q) const;
  using Query = int (NearestKdTree::*)(const State&) const;
  /// A leaf's scan (see block_nearest in the .cpp): the general one, or one for the layout of a
  /// builtin metric.
  using BlockKernel = BlockBest (*)(const Metric& metric, const double* rows, const State& q, int count,
                                    double best, double factor, double squared_factor);
  static BlockKernel block_kernel_for(const Metric& metric, LeafScan scan);
  /// A lower bound of the gap from q to the box of an internal node's child on the other side
  /// of its split from q: the gap to the split plane alone.
  Gap plane_gap(const Node& node, const State& q, bool far_is_right) const;
  /// Whether a vertex in a box with this gap may be at most `best` from q.
  bool may_hold(const Gap& gap, double best) const;
  /// The leaf's nearest slot among those that may be at most `best` from q; `columns`: the
  /// query and every stored angle are within [-pi, pi], so the columns' path may be used.
  BlockBest leaf_nearest(const Node& leaf, const State& q, double best, bool columns) const;
  void write_columns(int block, int slot, const State& s);
  /// The state in a slot as inserted (from the columns; 0 past the metric's coordinates).
  State stored(int block, int slot) const;
  bool angles_within_pi(const State& s) const;
  /// A state as the boxes hold it: angles wrapped, the coordinates the metric ignores 0.
  State box_point(const State& raw) const;
  void split(int leaf);
  void grow_box(Node& node, const State& s) const;

  const Metric& metric_;
  int bucket_;
  State axis_weight_{};            // the metric's weight on a lone gap along each coordinate
  State position_mask_{};          // 1 for the coordinates of the Euclidean block, else 0
  double squared_factor_ = 0.0;    // position_factor()^2
  State circumference_{};          // 2 pi for angles, inf for the other coordinates
  std::vector<Node> nodes_;
  std::vector<int> ids_;         // per block: the slots' vertex ids, ascending within a leaf
  std::vector<double> columns_;  // per block: metric_.dim rows of bucket() coordinates
  bool stored_angles_within_pi_ = true;
  int blocks_ = 0;
  int size_ = 0;
  Query query_ = nullptr;
  BlockKernel block_kernel_ = nullptr;
  mutable std::vector<Pending> stack_;  // query scratch, sized once
};

static_assert(NearestKdTree::kMaxBucket == NearestKdTree::bucket_for(kMaxStateDim) &&
                  NearestKdTree::bucket_for(1) % 8 == 0 && NearestKdTree::bucket_for(kMaxStateDim) % 8 == 0,
              "every bucket fits the scans' arrays, which take slots eight at a time");

}  // namespace rrtbench
