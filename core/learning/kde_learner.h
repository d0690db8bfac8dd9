#pragma once
// The kde sampler's learner (beyond the paper): the Gaussian kernel density on the normalised
// samples, whose kernels are the samples themselves, so its fit is Scott's per-coordinate
// bandwidth (core/kernel_density.h). Derived: reading recomputes the bandwidth and rejects a
// stored one that differs by more than 1e-12 relative.
#include "core/kernel_density.h"
#include "core/learning/learner.h"

namespace rrtbench {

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
