#include "core/planning/select_input.h"

#include <algorithm>

namespace rrtbench {

int select_input(const Problem& problem, const State& x_near, const State& x_rand, Candidates& scratch,
                 State* x_new, std::int64_t* checks) {
  const Metric& metric = *problem.metric;
  std::vector<State>& candidates = scratch.states;
  const bool rotated = problem.model->propagate_all_rotations(x_near, candidates, scratch.rotations);
  double d_min = metric(x_near, x_rand);
  int best = -1;
  const int n = problem.model->input_count();
  // The candidates' distances to x_rand are computed a block at a time, all at once; the
  // scan over them stays in input order.
  constexpr int kBlock = 64;
  double distance[kBlock];
  for (int start = 0; start < n; start += kBlock) {
    const int count = std::min(kBlock, n - start);
    metric.to_each(&candidates[static_cast<std::size_t>(start)], count, x_rand, distance);
    for (int k = 0; k < count; ++k) {
      const double d = distance[k];
      if (!(d < d_min)) continue;
      // MSL tests validity before x != x_near; the order cannot change the outcome or the
      // number of checks, since x == x_near gives d == d_min, which never passes d < d_min.
      const State& x = candidates[static_cast<std::size_t>(start + k)];
      if (x == x_near) continue;
      ++*checks;
      const bool valid = rotated ? state_valid(problem, x, scratch.rotations[static_cast<std::size_t>(start + k)])
                                 : state_valid(problem, x);
      if (valid) {
        d_min = d;
        best = start + k;
      }
    }
  }
  if (best >= 0) *x_new = candidates[best];
  return best;
}

}  // namespace rrtbench
