#pragma once
// C-PDF's learner (§3): one histogram per coordinate of the normalised samples, `bins` bins each
// (Distribution::bins, bin_of's rule). Derived. Section "histograms": [[bins counts] x dim].
#include <cstdint>
#include <vector>

#include "core/learning/learner.h"

namespace rrtbench {

inline constexpr const char* kHistogramsSection = "histograms";

/// Invariant: counts[i] has `bins` counts summing to |S|.
struct MarginalHistograms final : LearnedSection {
  std::vector<std::vector<std::uint64_t>> counts;  // [dim][bins]
  /// Histogram i as probabilities (count / |S|); they sum to 1.
  std::vector<double> probabilities(int i) const;
};

class HistogramsLearner final : public Learner {
 public:
  std::string_view name() const override { return "histograms"; }
  std::string_view section() const override { return kHistogramsSection; }
  std::string_view description() const override {
    return "C-PDF's per-coordinate histograms of the normalised samples (the paper's §3)";
  }
  bool derived() const override { return true; }
  bool in_format_v1() const override { return true; }
  bool section_is_array() const override { return true; }
  std::shared_ptr<const LearnedSection> fit(const Distribution& d, const StateSpace& space) const override;
  OrderedJson write(const LearnedSection& fitted, const Distribution& d) const override;
  std::shared_ptr<const LearnedSection> read(const Json& j, SectionInput& in) const override;
};

}  // namespace rrtbench
