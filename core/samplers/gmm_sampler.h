#pragma once
// GMM (beyond the paper): x_rand from the Gaussian mixture fitted to the normalised samples S
// (core/gaussian_mixture.h, stored in the distribution file). A draw: a component c with
// probability weight_c (one uniform01 against the cumulative weights), then r = mean_c + L_c z
// with z standard normal (core/normal_draw.h) and L_c the covariance's Cholesky factor, then
// r mapped to a state by UnitBox: the heading wraps, a point outside the other bounds is
// redrawn whole (counted: "redrawn" in the record). uniform_mix as for CustomSampler.
//
// The mixture is fitted on the normalised coordinates as S stores them, the heading as its value
// wrapped to [-pi, pi) (a cluster that straddles +-pi becomes two components, one at each end);
// its draws wrap back onto the circle, so the two halves meet again.
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "core/distribution.h"
#include "core/learning/gmm_learner.h"
#include "core/normal_draw.h"
#include "core/samplers/custom_sampler.h"
#include "core/samplers/unit_box.h"

namespace rrtbench {

class GmmSampler final : public Sampler {
 public:
  /// Throws std::invalid_argument when d does not fit space, has no fitted mixture, or
  /// uniform_mix is not in [0, 1].
  GmmSampler(const StateSpace& space, const Distribution& d, double uniform_mix)
      : mix_("gmm", space, uniform_mix), box_(space) {
    detail::check_custom_inputs("gmm", space, d);
    const auto* gmm = d.section<GmmSection>(kGmmSection);
    if (!gmm)
      throw std::invalid_argument("sampler gmm: the distribution has no fitted Gaussian mixture (\"gmm\"; an "
                                  "rrtbench-distribution/1 file, written before mixtures were fitted, has none): "
                                  "collect it again with rrtbench collect");
    mixture_ = gmm->mixture;
  }

  State sample(Rng& rng) override {
    if (const auto u = mix_.draw(rng)) return *u;
    ++draws_;
    for (;;) {
      State r = mixture_.draw(rng, normal_), s{};
      if (box_.to_state(r, s)) return s;
      ++redrawn_;
    }
  }

  void begin_run() override {
    draws_ = redrawn_ = 0;
    mix_.reset();
  }
  Json counters() const override { return {{"draws", draws_}, {"redrawn", redrawn_}, {"uniform_draws", mix_.draws()}}; }
  std::uint64_t redrawn() const { return redrawn_; }

 private:
  UniformMix mix_;
  UnitBox box_;
  GaussianMixture mixture_;
  NormalDraw normal_;
  std::uint64_t draws_ = 0, redrawn_ = 0;
};

}  // namespace rrtbench
