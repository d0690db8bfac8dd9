#pragma once
// A Gaussian kernel density over the first `dim` coordinates of a State: one kernel per
// point, with a diagonal bandwidth h (the same for every kernel). The bandwidth is Scott's rule
// per coordinate, h_i = sigma_i n^(-1 / (dim + 4)) with sigma_i the sample standard deviation
// (n - 1 in the denominator), floored at kMinBandwidth so that a coordinate without spread
// still has a density. On a circular coordinate (period 1, the normalised heading) sigma_i is the
// circular standard deviation sqrt(-2 ln R) / (2 pi), R the mean resultant length, so a cluster
// that straddles the seam is as tight as it is; h is then at most one period.
//
// Why Scott's rule and not likelihood cross-validation: it needs no tuning and no held-out data,
// and S is not independent draws but whole paths of correlated samples, so a leave-one-out
// likelihood would find each sample's path neighbours and choose a bandwidth too small (holding
// out whole collection paths would fix that, with only 5-40 paths per task to hold out). Scott's
// rule assumes independent draws from a near-normal density, which S is not; the learning curve
// (make samplers) measures what the rule gives.
#include <array>
#include <vector>

#include "core/state.h"

namespace rrtbench {

inline constexpr double kMinBandwidth = 1e-6;

/// `circular[i]`: coordinate i has period 1. Throws std::invalid_argument when points is empty
/// or a point is not finite.
State scott_bandwidth(const std::vector<State>& points, int dim, const std::array<bool, kMaxStateDim>& circular = {});

/// log of (1 / n) sum_j N(x; points[j], diag(h^2)) (no truncation, no wrapping).
double kernel_log_density(const std::vector<State>& points, int dim, const State& bandwidth, const State& x);

}  // namespace rrtbench
