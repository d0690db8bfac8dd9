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

#include "core/learning/learner.h"
#include "core/state.h"

namespace rrtbench {

inline constexpr double kMinBandwidth = 1e-6;

/// `circular[i]`: coordinate i has period 1. Throws std::invalid_argument when points is empty
/// or a point is not finite.
State scott_bandwidth(const std::vector<State>& points, int dim, const std::array<bool, kMaxStateDim>& circular = {});

/// log of (1 / n) sum_j N(x; points[j], diag(h^2)) (no truncation, no wrapping).
double kernel_log_density(const std::vector<State>& points, int dim, const State& bandwidth, const State& x);

inline constexpr const char* kKdeSection = "kde";

/// The kernel density's fit: its kernels are the normalised samples, so only the bandwidth.
struct KernelDensityFit final : LearnedSection {
  State bandwidth{};  // Scott's rule on the normalised samples
};

/// The kde sampler's learner. Derived. Section "kde": {"space": "normalised", "rule": "scott",
/// "bandwidth": [dim numbers]}; not in "/1" files (their bandwidth is derived from the samples).
class KdeLearner final : public Learner, public MarginalCurve {
 public:
  std::string_view name() const override { return "kde"; }
  std::string_view section() const override { return kKdeSection; }
  std::string_view description() const override {
    return "Gaussian kernel density on the normalised samples, Scott's per-coordinate bandwidth";
  }
  bool derived() const override { return true; }
  bool in_format_v1() const override { return false; }
  bool section_is_array() const override { return false; }
  std::shared_ptr<const LearnedSection> fit(const Distribution& d, const StateSpace& space) const override;
  OrderedJson write(const LearnedSection& fitted, const Distribution& d) const override;
  std::shared_ptr<const LearnedSection> read(const Json& j, SectionInput& in) const override;
  const MarginalCurve* curve() const override { return this; }
  Style style() const override { return {.order = 1, .color = "#a6611a", .linewidth = 1.2, .dashes = {4.0, 1.5}}; }
  std::string label(const LearnedSection&) const override { return "kernel density (kde, Scott's bandwidth)"; }
  /// Each kernel wrapped on a circular coordinate, else truncated to [0, 1] and renormalised
  /// (as the kde sampler redraws a coordinate's noise).
  std::vector<double> marginal(const LearnedSection& fitted, const Distribution& d, const StateSpace& space, int i,
                               const std::vector<double>& r) const override;
};

}  // namespace rrtbench
