#include "core/planning/select_input.h"

#include <algorithm>
#include <cmath>

#include "core/models/estimated_sincos.h"

namespace rrtbench {

int select_input(const Problem& problem, const State& x_near, const State& x_rand, Candidates& scratch,
                 State* x_new, std::int64_t* checks) {
  const Metric& metric = *problem.metric;
  const Model& model = *problem.model;
  std::vector<State>& candidates = scratch.states;
  // With estimated positions, a candidate is made exact only when its estimate's distance,
  // less the bound on its error, does not rule out d < d_min (NaN never rules it out): the
  // candidates that are scanned further, and so every check and the choice, are the same.
  const bool estimated = model.estimate_all(x_near, candidates, scratch.position_error, scratch.estimates);
  const bool rotated = !estimated && model.propagate_all_rotations(x_near, candidates, scratch.rotations);
  double d_min = metric(x_near, x_rand);
  int best = -1;
  const int n = model.input_count();
  // The candidates' distances to x_rand are computed a block at a time, all at once; the
  // scan over them stays in input order.
  constexpr int kBlock = 64;
  double distance[kBlock], at_least[kBlock];
  for (int start = 0; start < n; start += kBlock) {
    const int count = std::min(kBlock, n - start);
    metric.to_each(&candidates[static_cast<std::size_t>(start)], count, x_rand, distance);
    if (estimated)
      metric.position_error_lower_bounds(distance, &scratch.position_error[static_cast<std::size_t>(start)], count,
                                         at_least);
    for (int k = 0; k < count; ++k) {
      const int input = start + k;
      const std::size_t i = static_cast<std::size_t>(input);
      double d = distance[k];
      if (estimated) {
        if (at_least[k] >= d_min) continue;
        model.exact_position(x_near, scratch.estimates, input, candidates[i]);
        d = metric(candidates[i], x_rand);  // to_each's double (Metric.ToEachIsBetweenBitForBit)
      }
      if (!(d < d_min)) continue;
      // MSL tests validity before x != x_near; the order cannot change the outcome or the
      // number of checks, since x == x_near gives d == d_min, which never passes d < d_min.
      const State& x = candidates[i];
      if (x == x_near) continue;
      ++*checks;
      bool valid;
      if (rotated) {
        valid = state_valid(problem, x, scratch.rotations[i]);
      } else if (estimated && std::fabs(x[2]) <= kEstimatedSinCosRange) {
        // The collision test's pre-test needs the heading's rotation only within 1e-12.
        HeadingRotation rotation;
        estimated_sincos(x[2], rotation.sin, rotation.cos);
        valid = state_valid(problem, x, rotation);
      } else {
        valid = state_valid(problem, x);
      }
      if (valid) {
        d_min = d;
        best = input;
      }
    }
  }
  if (best >= 0) *x_new = candidates[best];
  return best;
}

}  // namespace rrtbench
