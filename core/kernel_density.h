#pragma once
// A Gaussian kernel density over the first `dim` coordinates of a State: one kernel per
// point, with a diagonal bandwidth h (the same for every kernel). The bandwidth is Scott's rule
// per coordinate, h_i = sigma_i n^(-1 / (dim + 4)) with sigma_i the sample standard deviation
// (n - 1 in the denominator), floored at kMinBandwidth so that a coordinate without spread
// still has a density.
#include <vector>

#include "core/state.h"

namespace rrtbench {

inline constexpr double kMinBandwidth = 1e-6;

/// Throws std::invalid_argument when points is empty or a point is not finite.
State scott_bandwidth(const std::vector<State>& points, int dim);

/// log of (1 / n) sum_j N(x; points[j], diag(h^2)) (no truncation, no wrapping).
double kernel_log_density(const std::vector<State>& points, int dim, const State& bandwidth, const State& x);

}  // namespace rrtbench
