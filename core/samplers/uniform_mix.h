#pragma once
// --uniform-mix L of the learned samplers and Halton (beyond the paper, off by default): with
// probability L a draw is U-PDF's instead of the sampler's own, so every region stays reachable.
// One uniform01 decides, drawn only when L > 0: with L = 0 the sampler's stream of draws is
// exactly its own.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/samplers/uniform_sampler.h"

namespace rrtbench {

class UniformMix {
 public:
  /// Throws std::invalid_argument naming `sampler` unless 0 <= fraction <= 1.
  UniformMix(const char* sampler, const StateSpace& space, double fraction) : uniform_(space), fraction_(fraction) {
    if (!(fraction >= 0.0 && fraction <= 1.0))
      throw std::invalid_argument(std::string("sampler ") + sampler + ": uniform_mix must be in [0, 1], found " +
                                  std::to_string(fraction));
  }

  /// U-PDF's draw when this draw is to be uniform; otherwise nothing, and the sampler draws.
  std::optional<State> draw(Rng& rng) {
    if (!(fraction_ > 0.0 && rng.uniform01() < fraction_)) return std::nullopt;
    ++draws_;
    return uniform_.sample(rng);
  }
  /// The uniform draws since construction or reset().
  std::uint64_t draws() const { return draws_; }
  void reset() { draws_ = 0; }

 private:
  UniformSampler uniform_;
  double fraction_;
  std::uint64_t draws_ = 0;
};

}  // namespace rrtbench
