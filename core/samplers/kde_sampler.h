#pragma once
// KDE (beyond the paper): x_rand from the Gaussian kernel density on the normalised samples S
// with Scott's per-coordinate bandwidth h (core/kernel_density.h, stored in the distribution
// file). A draw: a sample s of S chosen uniformly (uniform_below), then each coordinate in state
// order s_i + h_i z_i with z standard normal; the heading wraps onto the circle, and any other
// coordinate that falls outside [0, 1] is drawn again (its noise only; counted: "redrawn" in the
// record). The kernel is a product and the bounds a box, so this draws from every kernel
// truncated to the bounds and renormalised: each sample of S keeps weight 1 / |S| (a kernel at
// the boundary does not lose the mass that falls outside, as it would if whole points were
// redrawn), the usual renormalisation correction of a KDE on a bounded support.
// uniform_mix as for CustomSampler.
#include "core/distribution.h"
#include "core/learning/kde_learner.h"
#include "core/normal_draw.h"
#include "core/samplers/custom_sampler.h"
#include "core/samplers/unit_box.h"

namespace rrtbench {

class KdeSampler final : public Sampler {
 public:
  /// Throws std::invalid_argument when d does not fit space or uniform_mix is not in [0, 1].
  KdeSampler(const StateSpace& space, const Distribution& d, double uniform_mix)
      : space_(space), mix_("kde", space, uniform_mix), box_(space), centres_(d.normalised),
        bandwidth_(detail::learned_section<KernelDensityFit>("kde", d, kKdeSection).bandwidth) {
    detail::check_custom_inputs("kde", space, d);
  }

  State sample(Rng& rng) override {
    if (const auto u = mix_.draw(rng)) return *u;
    ++draws_;
    const State& c = centres_[static_cast<std::size_t>(uniform_below(rng, centres_.size()))];
    State r{};
    for (int i = 0; i < space_.dim; ++i) {
      r[i] = c[i] + bandwidth_[i] * normal_.draw(rng);
      while (!box_.inside(i, r[i])) {
        ++redrawn_;
        r[i] = c[i] + bandwidth_[i] * normal_.draw(rng);
      }
    }
    State s{};
    box_.to_state(r, s);  // inside: only wraps the heading
    return s;
  }

  void begin_run() override {
    draws_ = redrawn_ = 0;
    mix_.reset();
  }
  Json counters() const override { return {{"draws", draws_}, {"redrawn", redrawn_}, {"uniform_draws", mix_.draws()}}; }
  std::uint64_t redrawn() const { return redrawn_; }

 private:
  const StateSpace& space_;
  UniformMix mix_;
  UnitBox box_;
  const std::vector<State>& centres_;  // d's samples, not a copy: SamplerInputs' distribution outlives the sampler
  State bandwidth_;
  NormalDraw normal_;
  std::uint64_t draws_ = 0, redrawn_ = 0;
};

}  // namespace rrtbench
