#include "core/planning/select_input.h"

namespace rrtbench {

int select_input(const Problem& problem, const State& x_near, const State& x_rand,
                 std::span<State> candidates, State* x_new, std::int64_t* checks) {
  const Metric& metric = *problem.metric;
  problem.model->propagate_all(x_near, candidates);
  double d_min = metric(x_near, x_rand);
  int best = -1;
  const int n = problem.model->input_count();
  for (int i = 0; i < n; ++i) {
    const State& x = candidates[i];
    const double d = metric(x, x_rand);
    // MSL tests validity before x != x_near; the order cannot change the outcome or the
    // number of checks, since x == x_near gives d == d_min, which never passes d < d_min.
    if (d < d_min && x != x_near) {
      ++*checks;
      if (state_valid(problem, x)) {
        d_min = d;
        best = i;
      }
    }
  }
  if (best >= 0) *x_new = candidates[best];
  return best;
}

}  // namespace rrtbench
