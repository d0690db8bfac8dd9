#pragma once
// C*-PDF (§3, "with correlation"): draw one cell from the joint histogram of the collected
// samples S (joint_bins bins per coordinate, cell index first coordinate most significant; see
// core/learning/joint_histogram_learner.h), decode its per-coordinate bins b_i, then for each coordinate in state
// order s_i = L_i + r (U_i - L_i) with r = (b_i + u) / joint_bins, u = rng.uniform01().
//
// Rejection (the paper's method) proposes among all joint_bins^dim cells, so its cost grows
// with the number of cells over the number of non-empty ones; the alias table is O(1).
// Beyond the paper (off by default): uniform_mix, as for CustomSampler.
#include "core/learning/joint_histogram_learner.h"
#include "core/samplers/custom_sampler.h"

namespace rrtbench {

class CustomJointSampler final : public Sampler {
 public:
  /// Throws std::invalid_argument when d does not fit space or uniform_mix is not in [0, 1].
  CustomJointSampler(const StateSpace& space, const Distribution& d, DrawMethod draw,
                     double uniform_mix)
      : space_(space), mix_("custom-joint", space, uniform_mix), joint_bins_(d.joint_bins) {
    detail::check_custom_inputs("custom-joint", space, d);
    const auto& joint = detail::learned_section<JointHistogram>("custom-joint", d, kJointSection);
    std::vector<DiscreteDraw::Entry> entries;
    entries.reserve(joint.cells.size());
    for (const JointCell& c : joint.cells) entries.push_back({c.cell, c.count});
    cells_ = DiscreteDraw::from_sparse(joint.cell_count, entries, draw);
  }

  State sample(Rng& rng) override {
    if (const auto u = mix_.draw(rng)) return *u;
    int b[kMaxStateDim];
    decode_joint_cell(cells_.draw(rng), space_.dim, joint_bins_, b);
    State s{};
    for (int i = 0; i < space_.dim; ++i)
      s[i] = detail::point_in_bin(space_.lower[i], space_.upper[i], b[i], joint_bins_, rng);
    return s;
  }

  std::uint64_t cell_draws() const { return cells_.draws(); }
  std::uint64_t proposals() const { return cells_.proposals(); }
  std::uint64_t uniform_draws() const { return mix_.draws(); }
  const DiscreteDraw& joint() const { return cells_; }

 private:
  const StateSpace& space_;
  UniformMix mix_;
  int joint_bins_;
  DiscreteDraw cells_;
};

}  // namespace rrtbench
