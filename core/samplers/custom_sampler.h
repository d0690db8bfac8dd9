#pragma once
// C-PDF (§3): the coordinates of x_rand are independent. For each coordinate i, in state
// order: draw a bin b from histogram i of the collected samples S (alias table or the paper's
// rejection sampling, DrawMethod), then r = (b + u) / bins with u = rng.uniform01() (uniform in
// the bin), then s_i = L_i + r (U_i - L_i), clamped to [L_i, U_i] against rounding.
//
// Beyond the paper (off by default): with probability uniform_mix a U-PDF sample instead; the
// deciding uniform01() is drawn only when uniform_mix > 0.
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/distribution.h"
#include "core/learning/histograms_learner.h"
#include "core/samplers/discrete_draw.h"
#include "core/samplers/sampler.h"
#include "core/samplers/uniform_mix.h"

namespace rrtbench {

namespace detail {

/// Throws std::invalid_argument unless d was built for space's bounds (UniformMix checks the mix).
inline void check_custom_inputs(const char* sampler, const StateSpace& space, const Distribution& d) {
  const std::string who = std::string("sampler ") + sampler + ": ";
  if (d.dim != space.dim || d.names != space.names)
    throw std::invalid_argument(who + "the distribution's state (" + std::to_string(d.dim) +
                                " coordinates) is not the scenario's (" +
                                std::to_string(space.dim) + ")");
  for (int i = 0; i < space.dim; ++i)
    if (d.lower[i] != space.lower[i] || d.upper[i] != space.upper[i])
      throw std::invalid_argument(who + "the distribution was built for other bounds of " +
                                  space.names[i]);
  if (d.samples.empty()) throw std::invalid_argument(who + "the distribution is empty or not built");
}

/// d's section `key` as T; throws std::invalid_argument naming the sampler when d has none.
template <class T>
const T& learned_section(const char* sampler, const Distribution& d, const char* key) {
  const T* s = d.section<T>(key);
  if (!s)
    throw std::invalid_argument(std::string("sampler ") + sampler + ": the distribution has no \"" + key + "\" section");
  return *s;
}

/// s = L + r (U - L) for r = (bin + u) / bins, u = rng.uniform01(), never outside [L, U].
inline double point_in_bin(double lower, double upper, double bin, double bins, Rng& rng) {
  const double r = (bin + rng.uniform01()) / bins;
  return std::clamp(lower + r * (upper - lower), lower, upper);
}

}  // namespace detail

class CustomSampler final : public Sampler {
 public:
  /// Throws std::invalid_argument when d does not fit space or uniform_mix is not in [0, 1].
  CustomSampler(const StateSpace& space, const Distribution& d, DrawMethod draw,
                double uniform_mix)
      : space_(space), mix_("custom", space, uniform_mix) {
    detail::check_custom_inputs("custom", space, d);
    bins_per_dim_ = d.bins;
    const auto& histograms = detail::learned_section<MarginalHistograms>("custom", d, kHistogramsSection);
    for (int i = 0; i < space.dim; ++i)
      bins_[static_cast<std::size_t>(i)] =
          DiscreteDraw::from_dense(histograms.counts[static_cast<std::size_t>(i)], draw);
  }

  State sample(Rng& rng) override {
    if (const auto u = mix_.draw(rng)) return *u;
    State s{};
    for (int i = 0; i < space_.dim; ++i) {
      const auto b = static_cast<double>(bins_[static_cast<std::size_t>(i)].draw(rng));
      s[i] = detail::point_in_bin(space_.lower[i], space_.upper[i], b, bins_per_dim_, rng);
    }
    return s;
  }

  /// Bins drawn and proposals made (rejection: proposals / bin_draws is 1 / acceptance rate).
  std::uint64_t bin_draws() const { return sum(&DiscreteDraw::draws); }
  std::uint64_t proposals() const { return sum(&DiscreteDraw::proposals); }
  std::uint64_t uniform_draws() const { return mix_.draws(); }
  const DiscreteDraw& marginal(int i) const { return bins_.at(static_cast<std::size_t>(i)); }

 private:
  std::uint64_t sum(std::uint64_t (DiscreteDraw::*f)() const) const {
    std::uint64_t n = 0;
    for (int i = 0; i < space_.dim; ++i) n += (bins_[static_cast<std::size_t>(i)].*f)();
    return n;
  }

  const StateSpace& space_;
  UniformMix mix_;
  double bins_per_dim_ = 1.0;
  std::array<DiscreteDraw, kMaxStateDim> bins_;
};

}  // namespace rrtbench
