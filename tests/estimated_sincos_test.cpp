#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/models/estimated_sincos.h"
#include "core/random.h"

namespace rrtbench {
namespace {

struct Worst {
  double error = 0.0;
  double at = 0.0;
  void see(double theta) {
    double s = 0.0, c = 0.0;
    estimated_sincos(theta, s, c);
    const double e = std::fmax(std::fabs(s - std::sin(theta)), std::fabs(c - std::cos(theta)));
    if (!(e <= error)) error = e, at = theta;
  }
};

// The bound the estimates rely on, against libm itself, with a factor of 20 to spare: uniform
// angles over widening ranges up to kEstimatedSinCosRange, and the quadrant edges k pi/4 (where
// the reduction switches polynomial and sign) with their neighbours.
TEST(EstimatedSinCos, WithinItsBoundOfLibm) {
  Worst worst;
  Rng rng(3);
  for (const double range : {1.0, 4.0, 10.0, 1e3, kEstimatedSinCosRange})
    for (int k = 0; k < 400000; ++k) worst.see(rng.uniform(-range, range));
  for (int k = -200000; k <= 200000; ++k) {
    const double edge = k * (std::numbers::pi / 4.0);
    worst.see(edge);
    worst.see(std::nextafter(edge, -INFINITY));
    worst.see(std::nextafter(edge, INFINITY));
  }
  for (const double theta : {0.0, -0.0, 1e-300, -1e-300, 1e-8, kEstimatedSinCosRange, -kEstimatedSinCosRange})
    worst.see(theta);
  EXPECT_LT(worst.error, kEstimatedSinCosError / 20) << "at theta = " << worst.at;
  std::ostringstream text;
  text << worst.error;
  RecordProperty("worst_error", text.str());
}

// Exact values where libm's are exact.
TEST(EstimatedSinCos, ZeroIsExact) {
  double s = 1.0, c = 0.0;
  estimated_sincos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
}

// Beyond the range the values are unspecified (the quadrant's conversion to int is guarded, so
// the call is defined; GCC's -fsanitize=undefined, which make asan uses, does not include
// float-cast-overflow, so only the guard's review says so). Non-finite angles give NaN, as
// libm's do.
TEST(EstimatedSinCos, DefinedBeyondItsRange) {
  for (const double theta : {1e9, -1e12, 1e300}) {
    double s = 0.0, c = 0.0;
    estimated_sincos(theta, s, c);
  }
  for (const double theta : {INFINITY, -INFINITY, NAN}) {
    double s = 0.0, c = 0.0;
    estimated_sincos(theta, s, c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c)) << theta;
  }
}

}  // namespace
}  // namespace rrtbench
