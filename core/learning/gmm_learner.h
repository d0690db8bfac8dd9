#pragma once
// The Gaussian mixture's learner (beyond the paper): EM on the normalised samples, the number
// of components chosen by BIC (core/gaussian_mixture.h, default GmmFitOptions). Fitted, not
// derived: EM takes up to seconds, so reading checks the stored mixture instead of refitting it.
// Section "gmm" (optional): {"space": "normalised", "components": [{"weight", "mean": [dim],
// "covariance": [[dim] x dim]}, ...], "fit": {how it was fitted}}. Reading requires a proper
// mixture (make_gaussian_mixture's checks) with every mean inside the unit box, every variance
// at most 1, and at least 0.001 of its mass inside the bounds (estimated from 16,384 draws), so
// that the gmm sampler's redraws of out-of-bounds points end.
#include "core/gaussian_mixture.h"
#include "core/learning/learner.h"

namespace rrtbench {

inline constexpr const char* kGmmSection = "gmm";

struct GmmSection final : LearnedSection {
  GaussianMixture mixture;
  OrderedJson fit = OrderedJson::object();  // how it was fitted ("fit" in the file)
};

class GmmLearner final : public Learner, public MarginalCurve {
 public:
  std::string_view name() const override { return "gmm"; }
  std::string_view section() const override { return kGmmSection; }
  std::string_view description() const override {
    return "Gaussian mixture fitted by EM to the normalised samples, components chosen by BIC";
  }
  bool derived() const override { return false; }
  bool in_format_v1() const override { return false; }
  bool section_is_array() const override { return false; }
  std::shared_ptr<const LearnedSection> fit(const Distribution& d, const StateSpace& space) const override;
  OrderedJson write(const LearnedSection& fitted, const Distribution& d) const override;
  std::shared_ptr<const LearnedSection> read(const Json& j, SectionInput& in) const override;
  const MarginalCurve* curve() const override { return this; }
  Style style() const override { return {.order = 0, .color = "#008080", .linewidth = 1.4, .dashes = {}}; }
  std::string label(const LearnedSection& fitted) const override;
  /// A circular coordinate's mixture wraps; another's is the whole mixture truncated to [0, 1]
  /// and renormalised on r (trapezoids), as the sampler's whole-point redraws make it,
  /// approximately per coordinate.
  std::vector<double> marginal(const LearnedSection& fitted, const Distribution& d, const StateSpace& space, int i,
                               const std::vector<double>& r) const override;
};

}  // namespace rrtbench
