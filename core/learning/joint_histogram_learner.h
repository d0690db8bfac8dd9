#pragma once
// C*-PDF's learner (§3, "with correlation"): the joint histogram of the normalised samples,
// joint_bins bins per coordinate (Distribution::joint_bins). Derived. Joint cell: per-coordinate
// bins b_0..b_{dim-1}, flattened with the FIRST coordinate most significant (joint_cell_of):
//     cell = ((b_0 * B + b_1) * B + b_2) * B + ...,   B = joint_bins,  0 <= cell < B^dim.
// Only non-empty cells are stored. Section "joint": [[cell, count], ...], increasing cell.
#include <cstdint>
#include <vector>

#include "core/learning/learner.h"

namespace rrtbench {

inline constexpr const char* kJointSection = "joint";

struct JointCell {
  std::uint64_t cell = 0;  // flat index, first coordinate most significant
  std::uint64_t count = 0;
  bool operator==(const JointCell&) const = default;
};

/// Invariant: cells sorted by cell, counts > 0, summing to |S|; cell_count = joint_bins^dim.
struct JointHistogram final : LearnedSection {
  std::vector<JointCell> cells;
  std::uint64_t cell_count = 0;  // empty cells included
  /// The cells' probabilities (count / |S|), aligned with `cells`; they sum to 1.
  std::vector<double> probabilities() const;
};

class JointHistogramLearner final : public Learner {
 public:
  std::string_view name() const override { return "joint"; }
  std::string_view section() const override { return kJointSection; }
  std::string_view description() const override {
    return "C*-PDF's joint histogram of the normalised samples, non-empty cells only (the paper's §3)";
  }
  bool derived() const override { return true; }
  bool in_format_v1() const override { return true; }
  bool section_is_array() const override { return true; }
  std::shared_ptr<const LearnedSection> fit(const Distribution& d, const StateSpace& space) const override;
  OrderedJson write(const LearnedSection& fitted, const Distribution& d) const override;
  std::shared_ptr<const LearnedSection> read(const Json& j, SectionInput& in) const override;
};

}  // namespace rrtbench
