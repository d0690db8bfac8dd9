#pragma once
// MSL's SelectNode: a linear scan with strict '<', so the earliest of equally near vertices
// wins. The oracle that NearestKdTree is tested against, and the baseline it is benchmarked
// against.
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

}  // namespace rrtbench
