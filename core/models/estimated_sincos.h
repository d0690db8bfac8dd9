#pragma once
// sin and cos to within kEstimatedSinCosError of libm's, for estimates that are bounded, never
// for a value a run keeps: branch-free and inline, so a loop of them vectorises, where libm's
// sincos is a call per angle. The angle is reduced by pi/2 in two parts (the first with 33
// significant bits, so k times it is exact for |k| < 2^20) and sin and cos of the remainder,
// |r| <= pi/4 (plus rounding), come from their Taylor polynomials through r^13 and r^14 (the
// terms left out are below 2.1e-14 and 1.2e-15 there).
#include <cmath>

namespace rrtbench {

/// The largest |theta| estimated_sincos serves (its reduction stays exact well beyond it).
inline constexpr double kEstimatedSinCosRange = 1.0e5;
/// A bound on |estimated - libm| for sin and cos over |theta| <= kEstimatedSinCosRange, about
/// 40 times what the truncation and rounding can give (tests/estimated_sincos_test.cpp).
inline constexpr double kEstimatedSinCosError = 1.0e-12;

/// sin(theta) and cos(theta) within kEstimatedSinCosError of std::sin and std::cos when
/// |theta| <= kEstimatedSinCosRange; any value (or NaN) beyond.
inline void estimated_sincos(double theta, double& sin_out, double& cos_out) {
  constexpr double two_over_pi = 0.63661977236758134308;
  constexpr double round_shift = 0x1.8p52;  // adding and subtracting it rounds to an integer
  constexpr double pio2_hi = 1.57079632673412561417e+00;  // pi/2's first 33 bits
  constexpr double pio2_lo = 6.07710050650619224932e-11;  // pi/2 - pio2_hi
  const double k = (theta * two_over_pi + round_shift) - round_shift;
  const double r = (theta - k * pio2_hi) - k * pio2_lo, r2 = r * r;
  const double s =
      r + r * r2 *
              (-1.0 / 6.0 +
               r2 * (1.0 / 120.0 +
                     r2 * (-1.0 / 5040.0 + r2 * (1.0 / 362880.0 + r2 * (-1.0 / 39916800.0 + r2 / 6227020800.0)))));
  const double c =
      1.0 + r2 * (-0.5 + r2 * (1.0 / 24.0 +
                               r2 * (-1.0 / 720.0 +
                                     r2 * (1.0 / 40320.0 +
                                           r2 * (-1.0 / 3628800.0 +
                                                 r2 * (1.0 / 479001600.0 - r2 / 87178291200.0))))));
  // Quadrant q of theta: sin = (s, c, -s, -c)[q], cos = (c, -s, -c, s)[q]. Out of range, the
  // conversion's value does not matter.
  const int q = std::fabs(k) < 1.0e9 ? static_cast<int>(k) & 3 : 0;
  const double sv = (q & 1) ? c : s, cv = (q & 1) ? s : c;
  sin_out = (q & 2) ? -sv : sv;
  cos_out = ((q + 1) & 2) ? -cv : cv;
}

/// estimated_sincos for theta[0 .. n-1], vectorised for the machine (estimated_sincos.cpp).
void estimated_sincos_all(const double* theta, int n, double* sin_out, double* cos_out);

}  // namespace rrtbench
