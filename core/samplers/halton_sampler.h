#pragma once
// Halton (beyond the paper): U-PDF's support covered by a scrambled Halton sequence, a
// low-discrepancy baseline. Coordinate i is the radical inverse of the draw index n = 0, 1, ...
// in the i-th prime base b (2, 3, 5, 7, 11, 13), each digit position j through its own random
// permutation pi_j of {0..b-1} (random digit scrambling):
//     u_i(n) = sum_{j < D} pi_j(d_j(n)) b^-(j+1),   D: the least with b^D >= 2^53,
// which keeps the sequence's stratification (the first b^m values fall one in each interval of
// width b^-m) while making every run's sequence different. The permutations are drawn from the
// run's generator at the run's first Halton draw (so runs stay independent and replayable; a
// sampler reused for another run starts over at begin_run);
// after that a draw takes no random number, only uniform_mix's decision when it is > 0.
//
// A draw costs O(digits of n): the digits of n are kept and incremented with a carry, and the
// permuted zeros above n's top digit are one precomputed tail.
#include <algorithm>
#include <array>
#include <cstdint>

#include "core/samplers/discrete_draw.h"
#include "core/samplers/sampler.h"
#include "core/samplers/uniform_mix.h"

namespace rrtbench {

class HaltonSampler final : public Sampler {
 public:
  static constexpr std::array<int, kMaxStateDim> kBases = {2, 3, 5, 7, 11, 13};
  static constexpr int kMaxDigits = 53;  // base 2's D
  static constexpr int kMaxBase = 13;
  using Permutations = std::array<std::array<std::uint8_t, kMaxBase>, kMaxDigits>;

  /// Throws std::invalid_argument when uniform_mix is not in [0, 1].
  HaltonSampler(const StateSpace& space, double uniform_mix) : space_(space), mix_("halton", space, uniform_mix) {
    for (int i = 0; i < space.dim; ++i) {
      const int b = kBases[static_cast<std::size_t>(i)];
      double power = 1.0, inverse = 1.0;
      int d = 0;
      while (power < 0x1.0p53) {
        power *= b;
        inverse /= b;
        inv_power_[i][d++] = inverse;
      }
      digit_count_[i] = d;
    }
  }

  State sample(Rng& rng) override {
    if (const auto u = mix_.draw(rng)) return *u;
    if (!scrambled_) scramble(rng);
    State s{};
    for (int i = 0; i < space_.dim; ++i) {
      const double u = value(i);
      s[i] = std::clamp(space_.lower[i] + u * (space_.upper[i] - space_.lower[i]), space_.lower[i], space_.upper[i]);
    }
    advance();
    ++draws_;
    return s;
  }

  /// A new run: index 0 again, and a new scramble at its first draw.
  void begin_run() override {
    scrambled_ = false;
    std::fill(&digits_[0][0], &digits_[0][0] + kMaxStateDim * kMaxDigits, std::uint8_t{0});
    std::fill(top_, top_ + kMaxStateDim, 0);
    draws_ = 0;
    mix_.reset();
  }
  Json counters() const override { return {{"draws", draws_}, {"uniform_draws", mix_.draws()}}; }

  /// u_i(n) of the sum above for any n, straight from the definition (the tests' reference for
  /// the incremental draw). Precondition: the sampler has drawn its scramble.
  double radical_inverse(int i, std::uint64_t n) const {
    const auto b = static_cast<std::uint64_t>(kBases[static_cast<std::size_t>(i)]);
    double u = 0.0;
    int j = 0;
    for (; n > 0; n /= b, ++j) u += perm_[i][j][n % b] * inv_power_[i][j];
    return u + tail_[i][j];
  }
  const Permutations& permutations(int i) const { return perm_[i]; }

 private:
  void scramble(Rng& rng) {
    for (int i = 0; i < space_.dim; ++i) {
      const int b = kBases[static_cast<std::size_t>(i)];
      for (int j = 0; j < digit_count_[i]; ++j) {
        auto& p = perm_[i][j];
        for (int v = 0; v < b; ++v) p[v] = static_cast<std::uint8_t>(v);
        for (int v = b - 1; v > 0; --v) std::swap(p[v], p[uniform_below(rng, static_cast<std::uint64_t>(v) + 1)]);
      }
      // tail_[i][j]: the permuted zeros of digit positions j..D-1, deepest first.
      tail_[i][digit_count_[i]] = 0.0;
      for (int j = digit_count_[i] - 1; j >= 0; --j) tail_[i][j] = tail_[i][j + 1] + perm_[i][j][0] * inv_power_[i][j];
    }
    scrambled_ = true;
  }

  // The same sum as radical_inverse for the current index, from its kept digits.
  double value(int i) const {
    double u = 0.0;
    for (int j = 0; j < top_[i]; ++j) u += perm_[i][j][digits_[i][j]] * inv_power_[i][j];
    return u + tail_[i][top_[i]];
  }

  void advance() {
    for (int i = 0; i < space_.dim; ++i) {
      const int b = kBases[static_cast<std::size_t>(i)];
      int j = 0;
      while (++digits_[i][j] == b) digits_[i][j++] = 0;
      top_[i] = std::max(top_[i], j + 1);
    }
  }

  const StateSpace& space_;
  UniformMix mix_;
  bool scrambled_ = false;
  std::array<Permutations, kMaxStateDim> perm_{};
  double inv_power_[kMaxStateDim][kMaxDigits] = {};
  double tail_[kMaxStateDim][kMaxDigits + 1] = {};
  int digit_count_[kMaxStateDim] = {};
  std::uint8_t digits_[kMaxStateDim][kMaxDigits] = {};  // of the next index, least significant first
  int top_[kMaxStateDim] = {};                          // its significant digits
  std::uint64_t draws_ = 0;
};

}  // namespace rrtbench
