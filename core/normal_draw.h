#pragma once
// Standard normal draws from the run's Rng by the ziggurat method (Marsaglia & Tsang 2000) in
// Doornik's ZIGNOR form (2005: 128 layers, the layer index and the uniform from disjoint bits of
// one 64-bit draw, so they are independent). About 98.8 % of draws are one Rng::next(), a compare
// and a product; the rest take the wedge test (two exp) or the tail beyond r (Marsaglia's tail
// method, logs). Exact in distribution given the layer table, which the constructor computes
// from r and the layer area v; libm only, so a seed gives the same stream on every standard
// library that rounds exp, log and sqrt the same (glibc does).
#include <array>
#include <cmath>

#include "core/random.h"

namespace rrtbench {

class NormalDraw {
 public:
  static constexpr int kLayers = 128;
  static constexpr double kR = 3.442619855899;           // the base layer's right edge
  static constexpr double kArea = 9.91256303526217e-3;   // every layer's area

  NormalDraw() {
    double f = std::exp(-0.5 * kR * kR);
    x_[0] = kArea / f;  // the base layer with the tail, as a box of the same area
    x_[1] = kR;
    x_[kLayers] = 0.0;
    for (int i = 2; i < kLayers; ++i) {
      x_[i] = std::sqrt(-2.0 * std::log(kArea / x_[i - 1] + f));
      f = std::exp(-0.5 * x_[i] * x_[i]);
    }
    for (int i = 0; i < kLayers; ++i) ratio_[i] = x_[i + 1] / x_[i];
  }

  double draw(Rng& rng) {
    for (;;) {
      const std::uint64_t bits = rng.next();
      const double u = 2.0 * (static_cast<double>(bits >> 11) * 0x1.0p-53) - 1.0;
      const int i = static_cast<int>(bits & (kLayers - 1));
      if (std::fabs(u) < ratio_[i]) return u * x_[i];  // inside the layer's inner box
      if (i == 0) return tail(rng, u < 0.0);
      const double x = u * x_[i];  // in the wedge: accept under the density
      const double f0 = std::exp(-0.5 * (x_[i] * x_[i] - x * x));
      const double f1 = std::exp(-0.5 * (x_[i + 1] * x_[i + 1] - x * x));
      if (f1 + rng.uniform01() * (f0 - f1) < 1.0) return x;
    }
  }

 private:
  // |z| > kR: Marsaglia's tail method, uniforms in (0, 1] so the logs are finite.
  static double tail(Rng& rng, bool negative) {
    double x, y;
    do {
      x = std::log(1.0 - rng.uniform01()) / kR;
      y = std::log(1.0 - rng.uniform01());
    } while (-2.0 * y < x * x);
    return negative ? x - kR : kR - x;
  }

  std::array<double, kLayers + 1> x_{};
  std::array<double, kLayers> ratio_{};
};

}  // namespace rrtbench
