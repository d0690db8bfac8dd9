// The learned densities beyond the paper (core/gaussian_mixture.h, core/kernel_density.h), their
// samplers (gmm, kde) and the scrambled Halton sampler.
//
// Goodness of fit: Kolmogorov-Smirnov on each coordinate's marginal against its closed-form CDF,
// at the p = 0.001 critical value 1.9495 / sqrt(n) (asymptotic; n = 40,000 here). Every test has
// a fixed seed, so a pass is deterministic; the critical value says how surprising the fixed draw
// would be if the method were wrong. scikit-learn agreement is tests/density_oracle.py's.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <numbers>
#include <set>

#include "allocation_counter.h"
#include "core/distribution.h"
#include "core/distribution_file.h"
#include "core/gaussian_mixture.h"
#include "core/kernel_density.h"
#include "core/normal_draw.h"
#include "core/planning/rrt.h"
#include "core/samplers/gmm_sampler.h"
#include "core/samplers/halton_sampler.h"
#include "core/samplers/kde_sampler.h"
#include "core/samplers/sampler_registry.h"
#include "test_support.h"
#include "tests/learned_sections.h"

namespace rrtbench {
namespace {

constexpr double kKs999 = 1.9495;

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

// max |empirical CDF - cdf| over the sorted values.
template <class Cdf>
double ks_statistic(std::vector<double> values, Cdf cdf) {
  std::sort(values.begin(), values.end());
  const double n = static_cast<double>(values.size());
  double d = 0.0;
  for (std::size_t j = 0; j < values.size(); ++j) {
    const double f = cdf(values[j]);
    d = std::max({d, std::fabs(f - static_cast<double>(j) / n), std::fabs(static_cast<double>(j + 1) / n - f)});
  }
  return d;
}

StateSpace box_space(int dim) {
  StateSpace s;
  s.dim = dim;
  for (int i = 0; i < dim; ++i) {
    s.names.push_back(std::string(1, static_cast<char>('a' + i)));  // (not "c" + to_string: GCC 12's -Wrestrict misfires)
    s.is_angle.push_back(false);
    s.lower[i] = 0.0;
    s.upper[i] = 1.0;
  }
  return s;
}

// A space with a heading: x in [0, 2], theta in [-pi, pi].
StateSpace heading_space() {
  StateSpace s;
  s.dim = 2;
  s.names = {"x_m", "theta_rad"};
  s.is_angle = {false, true};
  s.lower = {0.0, -std::numbers::pi};
  s.upper = {2.0, std::numbers::pi};
  return s;
}

GaussianComponent component(double weight, std::vector<double> mean, std::vector<double> sd, double correlation = 0.0) {
  GaussianComponent g;
  g.weight = weight;
  for (std::size_t i = 0; i < mean.size(); ++i) {
    g.mean[i] = mean[i];
    g.covariance[i * kMaxStateDim + i] = sd[i] * sd[i];
  }
  if (mean.size() >= 2) g.covariance[1] = g.covariance[kMaxStateDim] = correlation * sd[0] * sd[1];
  return g;
}

// Points drawn from a known mixture (normalised coordinates).
std::vector<State> draw_mixture(const GaussianMixture& m, int n, std::uint64_t seed) {
  Rng rng(seed);
  NormalDraw normal;
  std::vector<State> out;
  for (int j = 0; j < n; ++j) out.push_back(m.draw(rng, normal));
  return out;
}

const GaussianMixture& three_blobs() {
  static const GaussianMixture m = make_gaussian_mixture(
      2, {component(0.5, {0.25, 0.3}, {0.04, 0.06}, 0.5), component(0.3, {0.7, 0.7}, {0.05, 0.03}),
          component(0.2, {0.3, 0.8}, {0.03, 0.03}, -0.3)});
  return m;
}

// A distribution over `space` whose S is `points` (state units), with `mixture` as its fit.
Distribution distribution_with(const StateSpace& space, const std::vector<State>& points,
                               std::optional<GaussianMixture> mixture) {
  Distribution d = make_distribution("density-test", 1, space, points, 10, 10);
  if (mixture) {
    auto gmm = std::make_shared<GmmSection>();
    gmm->mixture = std::move(*mixture);
    d.sections[kGmmSection] = std::move(gmm);
  }
  return d;
}

TEST(NormalDraw, MatchesTheStandardNormal) {
  Rng rng(3);
  NormalDraw normal;
  std::vector<double> v(40000);
  for (double& x : v) x = normal.draw(rng);
  EXPECT_LT(ks_statistic(v, normal_cdf), kKs999 / std::sqrt(v.size()));
}

// The tail beyond the base layer's edge r (about 1 draw in 1,700) is drawn by its own method:
// enough draws to see it, its share and its shape.
TEST(NormalDraw, TheTailBeyondTheBaseLayerIsRight) {
  Rng rng(5);
  NormalDraw normal;
  const double r = NormalDraw::kR;
  const long n = 10'000'000;
  std::vector<double> tail;
  for (long j = 0; j < n; ++j) {
    const double z = normal.draw(rng);
    if (std::fabs(z) > r) tail.push_back(std::fabs(z));
  }
  const double p = 2.0 * normal_cdf(-r);  // 5.77e-4
  EXPECT_NEAR(static_cast<double>(tail.size()) / n, p, 5.0 * std::sqrt(p / n));
  auto cdf = [&](double x) { return (normal_cdf(x) - normal_cdf(r)) / (1.0 - normal_cdf(r)); };  // |z| given |z| > r
  EXPECT_LT(ks_statistic(tail, cdf), kKs999 / std::sqrt(static_cast<double>(tail.size())));
}

TEST(GaussianMixture, LogDensityIsTheClosedForm) {
  const GaussianMixture one = make_gaussian_mixture(2, {component(1.0, {0.5, 0.5}, {0.1, 0.2})});
  State x{};
  x[0] = 0.6;
  x[1] = 0.1;
  // log N = -log(2 pi sd0 sd1) - ((x0-m0)/sd0)^2 / 2 - ((x1-m1)/sd1)^2 / 2.
  const double expected = -std::log(2.0 * std::numbers::pi * 0.1 * 0.2) - 0.5 * (1.0 + 4.0);
  EXPECT_NEAR(one.log_density(x), expected, 1e-12);
  // Two identical halves are the same density.
  const GaussianMixture two = make_gaussian_mixture(2, {component(0.5, {0.5, 0.5}, {0.1, 0.2}), component(0.5, {0.5, 0.5}, {0.1, 0.2})});
  EXPECT_NEAR(two.log_density(x), expected, 1e-12);
}

TEST(GaussianMixture, RefusesWhatIsNotAMixture) {
  EXPECT_THROW(make_gaussian_mixture(2, {}), std::invalid_argument);
  EXPECT_THROW(make_gaussian_mixture(2, {component(0.7, {0.5, 0.5}, {0.1, 0.1})}), std::invalid_argument);  // sums to 0.7
  EXPECT_THROW(make_gaussian_mixture(2, {component(1.0, {0.5, 0.5}, {0.1, 0.1}, 1.5)}), std::invalid_argument);  // not PD
  GaussianComponent asym = component(1.0, {0.5, 0.5}, {0.1, 0.1});
  asym.covariance[1] = 0.001;
  EXPECT_THROW(make_gaussian_mixture(2, {asym}), std::invalid_argument);
  GaussianComponent nan = component(1.0, {0.5, 0.5}, {0.1, 0.1});
  nan.mean[0] = NAN;
  EXPECT_THROW(make_gaussian_mixture(2, {nan}), std::invalid_argument);
}

TEST(GaussianMixtureFit, RecoversAKnownMixtureAndChoosesItsSizeByBic) {
  const GaussianMixture& truth = three_blobs();
  const std::vector<State> points = draw_mixture(truth, 3000, 11);
  const GmmFit fit = fit_gaussian_mixture(points, 2);
  ASSERT_EQ(fit.mixture.components.size(), 3u) << "BIC chose another size";
  ASSERT_EQ(fit.bic.size(), 8u);
  EXPECT_EQ(std::min_element(fit.bic.begin(), fit.bic.end()) - fit.bic.begin(), 2);
  EXPECT_TRUE(fit.converged);
  for (const GaussianComponent& t : truth.components) {
    // The fitted component nearest this true mean.
    const GaussianComponent* best = nullptr;
    double gap = INFINITY;
    for (const GaussianComponent& f : fit.mixture.components) {
      const double g = std::hypot(f.mean[0] - t.mean[0], f.mean[1] - t.mean[1]);
      if (g < gap) gap = g, best = &f;
    }
    EXPECT_LT(gap, 0.01);
    EXPECT_NEAR(best->weight, t.weight, 0.03);
    for (int k : {0, 1, kMaxStateDim + 1}) EXPECT_NEAR(best->covariance[k], t.covariance[k], 0.25 * t.covariance[0] + 3e-4);
  }
  // The fit's likelihood is at least the truth's (EM maximises it), and not far above.
  double truth_ll = 0.0;
  for (const State& p : points) truth_ll += truth.log_density(p);
  truth_ll /= static_cast<double>(points.size());
  EXPECT_GE(fit.mean_log_likelihood, truth_ll - 1e-9);
  EXPECT_LT(fit.mean_log_likelihood, truth_ll + 0.02);
}

TEST(GaussianMixtureFit, IsAFunctionOfThePointsAndOptions) {
  const std::vector<State> points = draw_mixture(three_blobs(), 500, 5);
  const GmmFit a = fit_gaussian_mixture(points, 2), b = fit_gaussian_mixture(points, 2);
  ASSERT_EQ(a.mixture.components.size(), b.mixture.components.size());
  for (std::size_t c = 0; c < a.mixture.components.size(); ++c) {
    EXPECT_EQ(a.mixture.components[c].mean, b.mixture.components[c].mean);
    EXPECT_EQ(a.mixture.components[c].covariance, b.mixture.components[c].covariance);
  }
  EXPECT_EQ(a.bic, b.bic);
}

// The EM fit's doubles are part of every distribution file and of every gmm-sampler run, so a
// faster fit must give the same ones: fits of 1 to 8 components (fit_gaussian_mixture_k) on
// clouds of odd and even sizes in 2, 3 and 6 dimensions, hashed bit for bit against the values
// the Eigen-only fit gave. Up to 300 points: beyond about 390 Eigen's products block their inner
// dimension by the CPU's L1 cache size, and the sums then depend on the machine.
std::uint64_t fit_bits(const GmmFit& fit) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&](double v) { h = (h ^ std::bit_cast<std::uint64_t>(v)) * 1099511628211ULL; };
  mix(fit.mean_log_likelihood);
  for (const GaussianComponent& g : fit.mixture.components) {
    mix(g.weight);
    mix(g.log_det);
    for (double v : g.mean) mix(v);
    for (double v : g.covariance) mix(v);
  }
  return h;
}

TEST(GaussianMixtureFit, SameDoublesAsTheEigenFit) {
  std::uint64_t all = 0;
  for (const int dim : {2, 3, 6})
    for (const int n : {37, 100, 257, 300}) {
      Rng rng(static_cast<std::uint64_t>(100 * dim + n));
      std::vector<State> points(static_cast<std::size_t>(n));
      for (State& p : points) {
        const double centre = rng.uniform01() < 0.5 ? 0.3 : 0.7;
        for (int i = 0; i < dim; ++i) p[i] = centre + 0.1 * (rng.uniform01() + rng.uniform01() - 1.0) + 0.05 * i;
      }
      for (int k = 1; k <= 8; ++k) all = all * 31 + fit_bits(fit_gaussian_mixture_k(points, dim, k, {}));
    }
  EXPECT_EQ(all, 15694279841270065219ULL);
}

TEST(GaussianMixtureFit, HandlesDegenerateData) {
  // All points equal: the regulariser keeps the covariance positive definite.
  std::vector<State> same(50, State{0.5, 0.5});
  const GmmFit fit = fit_gaussian_mixture(same, 2);
  EXPECT_EQ(fit.mixture.components.size(), 1u);
  EXPECT_NEAR(fit.mixture.components[0].covariance[0], 1e-6, 1e-12);
  // Fewer points than components: the larger counts are skipped.
  const GmmFit three = fit_gaussian_mixture({State{0.1, 0.1}, State{0.9, 0.9}, State{0.5, 0.2}}, 2);
  EXPECT_TRUE(std::isinf(three.bic.back()));
  // 19 points in 6-D: two full-covariance components have 55 parameters, so only one is fitted.
  std::vector<State> few;
  Rng rng(3);
  for (int j = 0; j < 19; ++j) {
    State p{};
    for (int i = 0; i < 6; ++i) p[i] = rng.uniform01();
    few.push_back(p);
  }
  const GmmFit small = fit_gaussian_mixture(few, 6);
  EXPECT_EQ(small.mixture.components.size(), 1u);
  EXPECT_TRUE(std::isfinite(small.bic[0]));
  for (std::size_t k = 1; k < small.bic.size(); ++k) EXPECT_TRUE(std::isinf(small.bic[k])) << k + 1 << " components";
  EXPECT_THROW(fit_gaussian_mixture({State{NAN, 0.0}}, 2), std::invalid_argument);
}

TEST(KernelDensity, ScottsRuleAndTheDensityAreTheClosedForms) {
  // Points 0 and 1: sigma = sqrt(1/2), n^(-1/5) in one dimension.
  const State h = scott_bandwidth({State{0.0}, State{1.0}}, 1);
  EXPECT_NEAR(h[0], std::sqrt(0.5) * std::pow(2.0, -0.2), 1e-15);
  // One kernel is a normal density.
  State bw{};
  bw[0] = 0.1;
  bw[1] = 0.2;
  const State x{0.6, 0.1};
  EXPECT_NEAR(kernel_log_density({State{0.5, 0.5}}, 2, bw, x), -std::log(2.0 * std::numbers::pi * 0.1 * 0.2) - 2.5, 1e-12);
  // No spread: the floor.
  EXPECT_EQ(scott_bandwidth({State{0.3}, State{0.3}}, 1)[0], kMinBandwidth);
  // On the circle a cluster across the seam is as tight as one elsewhere: the circular standard
  // deviation sqrt(-2 ln R) / (2 pi), the same for the points shifted by half a period.
  const std::vector<State> seam = {State{0.98}, State{0.99}, State{0.01}, State{0.02}};
  const std::vector<State> middle = {State{0.48}, State{0.49}, State{0.51}, State{0.52}};
  std::array<bool, kMaxStateDim> circular{};
  circular[0] = true;
  const double h_seam = scott_bandwidth(seam, 1, circular)[0];
  EXPECT_NEAR(h_seam, scott_bandwidth(middle, 1, circular)[0], 1e-12);
  // A tight cluster's circular deviation is its linear one (over n, not n - 1, for R's mean).
  EXPECT_NEAR(h_seam, scott_bandwidth(middle, 1)[0] * std::sqrt(3.0 / 4.0), 0.01 * h_seam);
  EXPECT_GT(scott_bandwidth(seam, 1)[0], 10.0 * h_seam);             // the linear rule sees a spread-out set
}

TEST(GmmSampler, DrawsFollowTheMixture) {
  const StateSpace space = box_space(2);
  const GaussianMixture& m = three_blobs();
  const Distribution d = distribution_with(space, draw_mixture(m, 200, 1), m);
  GmmSampler sampler(space, d, 0.0);
  Rng rng(7);
  std::vector<double> x0, x1;
  for (int j = 0; j < 40000; ++j) {
    const State s = sampler.sample(rng);
    x0.push_back(s[0]);
    x1.push_back(s[1]);
  }
  for (int i : {0, 1}) {
    auto cdf = [&](double v) {
      double f = 0.0;
      for (const GaussianComponent& g : m.components)
        f += g.weight * normal_cdf((v - g.mean[i]) / std::sqrt(g.covariance[i * kMaxStateDim + i]));
      return f;
    };
    EXPECT_LT(ks_statistic(i == 0 ? x0 : x1, cdf), kKs999 / std::sqrt(40000.0)) << "coordinate " << i;
  }
  EXPECT_EQ(sampler.redrawn(), 0u);  // every component lies > 5 sd inside the box
}

TEST(GmmSampler, RedrawsOutOfBoundsPointsAndCountsThem) {
  // One component at x = 0.02 with sd 0.05 in [0, 1]: P(outside) = Phi(-0.4) + Phi(-19.6).
  const StateSpace space = box_space(1);
  const GaussianMixture m = make_gaussian_mixture(1, {component(1.0, {0.02}, {0.05})});
  const Distribution d = distribution_with(space, {State{0.02}, State{0.03}}, m);
  GmmSampler sampler(space, d, 0.0);
  Rng rng(9);
  std::vector<double> v;
  for (int j = 0; j < 40000; ++j) {
    v.push_back(sampler.sample(rng)[0]);
    ASSERT_GE(v.back(), 0.0);
  }
  // Redraws per accepted draw are geometric: mean p / (1 - p).
  const double p = normal_cdf(-0.4);
  const double per_draw = static_cast<double>(sampler.redrawn()) / 40000.0;
  const double sd = std::sqrt(p) / (1.0 - p) / std::sqrt(40000.0);
  EXPECT_NEAR(per_draw, p / (1.0 - p), 5.0 * sd);
  // And the draws follow the truncated normal.
  auto cdf = [&](double x) { return (normal_cdf((x - 0.02) / 0.05) - p) / (1.0 - p); };
  EXPECT_LT(ks_statistic(v, cdf), kKs999 / std::sqrt(40000.0));
  EXPECT_EQ(sampler.counters()["redrawn"], sampler.redrawn());
  EXPECT_EQ(sampler.counters()["draws"], 40000u);
}

TEST(GmmSampler, TheHeadingWrapsInsteadOfBeingRedrawn) {
  // theta's component at normalised 0.98 (just below +pi), sd 0.05: the mass above 1 lands just
  // above -pi, and nothing is redrawn.
  const StateSpace space = heading_space();
  const GaussianMixture m = make_gaussian_mixture(2, {component(1.0, {0.5, 0.98}, {0.01, 0.05})});
  const Distribution d = distribution_with(space, {State{1.0, 3.0}, State{1.0, 3.1}}, m);
  GmmSampler sampler(space, d, 0.0);
  Rng rng(4);
  int wrapped = 0;
  const int n = 40000;
  for (int j = 0; j < n; ++j) {
    const State s = sampler.sample(rng);
    ASSERT_GE(s[1], -std::numbers::pi);
    ASSERT_LE(s[1], std::numbers::pi);
    wrapped += s[1] < 0.0;
  }
  const double p = 1.0 - normal_cdf(0.4);
  EXPECT_NEAR(wrapped / static_cast<double>(n), p, 5.0 * std::sqrt(p * (1 - p) / n));
  EXPECT_EQ(sampler.redrawn(), 0u);
}

TEST(GmmSampler, NeedsAFittedMixture) {
  const StateSpace space = box_space(2);
  const Distribution d = distribution_with(space, {State{0.5, 0.5}}, std::nullopt);
  try {
    GmmSampler sampler(space, d, 0.0);
    FAIL() << "built without a mixture";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no fitted Gaussian mixture"), std::string::npos) << e.what();
  }
}

TEST(KdeSampler, DrawsFollowTheKernelsTruncatedToTheBounds) {
  const StateSpace space = box_space(2);
  // One centre near each lower bound, so truncation matters there.
  const std::vector<State> centres = {State{0.03, 0.4}, State{0.35, 0.6}, State{0.7, 0.02}, State{0.6, 0.45}};
  const Distribution d = distribution_with(space, centres, std::nullopt);
  KdeSampler sampler(space, d, 0.0);
  Rng rng(12);
  std::vector<double> v[2];
  for (int j = 0; j < 40000; ++j) {
    const State s = sampler.sample(rng);
    v[0].push_back(s[0]);
    v[1].push_back(s[1]);
  }
  // Each kernel truncated to [0, 1] and renormalised, every centre weighing 1 / |S|.
  for (int i : {0, 1}) {
    const double h = bandwidth_of(d)[i];
    auto cdf = [&](double x) {
      double f = 0.0;
      for (const State& c : centres) {
        const double lo = normal_cdf((0.0 - c[i]) / h), hi = normal_cdf((1.0 - c[i]) / h);
        f += (normal_cdf((x - c[i]) / h) - lo) / (hi - lo) / static_cast<double>(centres.size());
      }
      return f;
    };
    EXPECT_LT(ks_statistic(v[i], cdf), kKs999 / std::sqrt(40000.0)) << "coordinate " << i;
  }
  EXPECT_GT(sampler.redrawn(), 0u);
}

TEST(LearnedSamplers, DrawWithoutAllocating) {
  const StateSpace space = box_space(2);
  const GaussianMixture& m = three_blobs();
  const Distribution d = distribution_with(space, draw_mixture(m, 300, 2), m);
  GmmSampler gmm(space, d, 0.2);
  KdeSampler kde(space, d, 0.2);
  HaltonSampler halton(space, 0.2);
  Rng rng(1);
  halton.sample(rng);  // the scramble is drawn (into storage sized at construction) here
  const long before = testing::allocation_count();
  for (int j = 0; j < 10000; ++j) {
    gmm.sample(rng);
    kde.sample(rng);
    halton.sample(rng);
  }
  EXPECT_EQ(testing::allocation_count(), before);
}

// --- Halton ---------------------------------------------------------------------------------

// Warnock's closed form of the L2-star discrepancy of points in [0, 1]^dim.
double l2_star_discrepancy(const std::vector<State>& x, int dim) {
  const double n = static_cast<double>(x.size());
  double a = 0.0, b = 0.0;
  for (const State& p : x) {
    double prod = 1.0;
    for (int k = 0; k < dim; ++k) prod *= 1.0 - p[k] * p[k];
    a += prod;
  }
  for (const State& p : x)
    for (const State& q : x) {
      double prod = 1.0;
      for (int k = 0; k < dim; ++k) prod *= 1.0 - std::max(p[k], q[k]);
      b += prod;
    }
  return std::sqrt(std::pow(3.0, -dim) - std::pow(2.0, 1 - dim) / n * a + b / (n * n));
}

std::vector<State> draws(Sampler& s, int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<State> out;
  for (int j = 0; j < n; ++j) out.push_back(s.sample(rng));
  return out;
}

TEST(HaltonSampler, IncrementalDrawsAreTheRadicalInverseExactly) {
  const StateSpace space = box_space(6);
  HaltonSampler h(space, 0.0);
  const std::vector<State> v = draws(h, 5000, 3);
  for (std::uint64_t n = 0; n < v.size(); ++n)
    for (int i = 0; i < 6; ++i) ASSERT_EQ(v[n][i], h.radical_inverse(i, n)) << "n " << n << " coordinate " << i;
  // Each used digit position's permutation is a permutation (base b uses D with b^D >= 2^53).
  for (int i = 0; i < 6; ++i) {
    const int b = HaltonSampler::kBases[static_cast<std::size_t>(i)];
    int digits = 0;
    for (double power = 1.0; power < 0x1.0p53; power *= b) ++digits;
    for (int j = 0; j < digits; ++j) {
      const auto& p = h.permutations(i)[static_cast<std::size_t>(j)];
      std::set<int> seen(p.begin(), p.begin() + b);
      ASSERT_EQ(static_cast<int>(seen.size()), b);
      ASSERT_EQ(*seen.rbegin(), b - 1);
    }
  }
}

TEST(HaltonSampler, TheFirstBToTheMPointsAreStratified) {
  const StateSpace space = box_space(3);
  HaltonSampler h(space, 0.0);
  const std::vector<State> v = draws(h, 3125, 8);
  for (int i = 0; i < 3; ++i) {
    const int b = HaltonSampler::kBases[static_cast<std::size_t>(i)];
    int count = 1;
    while (count * b <= 3125) count *= b;  // 2048, 2187, 3125
    std::vector<int> cells(static_cast<std::size_t>(count), 0);
    for (int n = 0; n < count; ++n) ++cells[static_cast<std::size_t>(v[static_cast<std::size_t>(n)][i] * count)];
    EXPECT_TRUE(std::all_of(cells.begin(), cells.end(), [](int c) { return c == 1; })) << "coordinate " << i;
  }
}

TEST(HaltonSampler, HasLowerDiscrepancyThanUniformAtEqualN) {
  for (int dim : {3, 6}) {
    const StateSpace space = box_space(dim);
    double uniform_mean = 0.0;
    const auto uniform = sampler_spec("uniform").make({&space, {}, 0.05, nullptr, Json::object()});
    for (std::uint64_t seed = 1; seed <= 5; ++seed) uniform_mean += l2_star_discrepancy(draws(*uniform, 1000, seed), dim) / 5.0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      HaltonSampler h(space, 0.0);
      EXPECT_LT(l2_star_discrepancy(draws(h, 1000, seed), dim), 0.5 * uniform_mean) << dim << "-D, seed " << seed;
    }
  }
}

TEST(HaltonSampler, EachRunHasItsOwnScrambleAndReplays) {
  const StateSpace space = box_space(3);
  HaltonSampler a(space, 0.0), b(space, 0.0), c(space, 0.0);
  const auto va = draws(a, 100, 1), vb = draws(b, 100, 1), vc = draws(c, 100, 2);
  EXPECT_EQ(va, vb);
  EXPECT_NE(va, vc);
}

TEST(HaltonSampler, MixesWithUniform) {
  const StateSpace space = box_space(2);
  HaltonSampler h(space, 0.25);
  draws(h, 20000, 5);
  const double uniform_share = h.counters()["uniform_draws"].get<double>() / 20000.0;
  EXPECT_NEAR(uniform_share, 0.25, 5.0 * std::sqrt(0.25 * 0.75 / 20000));
}

// --- The distribution file ------------------------------------------------------------------

Scenario scenario_of(const StateSpace& space) {
  Scenario s;
  s.name = "density-test";
  s.content_hash = 1;
  s.space = space;
  return s;
}

TEST(DistributionFile, KeepsTheFitsAndChecksThem) {
  const StateSpace space = box_space(2);
  Distribution d = make_distribution("density-test", 1, space, draw_mixture(three_blobs(), 400, 3), 10, 10);
  fit_learners(d, space, builtin_learners());
  const OrderedJson j = distribution_to_json(d, OrderedJson::object());
  const Distribution back = distribution_from_json(Json::parse(j.dump()), "f.json", scenario_of(space));
  ASSERT_TRUE(has_gmm(back));
  ASSERT_EQ(gmm_of(back).mixture.components.size(), gmm_of(d).mixture.components.size());
  for (std::size_t c = 0; c < gmm_of(d).mixture.components.size(); ++c) {
    EXPECT_EQ(gmm_of(back).mixture.components[c].mean, gmm_of(d).mixture.components[c].mean);
    EXPECT_EQ(gmm_of(back).mixture.components[c].cholesky, gmm_of(d).mixture.components[c].cholesky);
  }
  EXPECT_EQ(bandwidth_of(back), bandwidth_of(d));
  EXPECT_EQ(gmm_of(back).fit["chosen_by"], "BIC");

  auto refused = [&](auto edit, const std::string& where) {
    Json bad = Json::parse(j.dump());
    edit(bad);
    try {
      (void)distribution_from_json(bad, "f.json", scenario_of(space));
      ADD_FAILURE() << "accepted an edit at " << where;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("f.json: " + where), std::string::npos) << e.what();
    }
  };
  refused([](Json& b) { b["kde"]["bandwidth"][0] = 0.5; }, "/kde/bandwidth/0");
  refused([](Json& b) { b["gmm"]["components"][0]["weight"] = 5.0; }, "/gmm/components");
  refused([](Json& b) { b["gmm"]["components"][0]["mean"][1] = 1.5; }, "/gmm/components/0/mean/1");
  refused([](Json& b) { b["gmm"]["components"][0]["covariance"][0][0] = 2.0; }, "/gmm/components/0/covariance");
  refused([](Json& b) { b["gmm"]["components"][0]["covariance"][0][1] = 0.3; }, "/gmm/components");
  refused([](Json& b) { b["gmm"]["components"][0]["covariance"].erase(1); }, "/gmm/components/0/covariance");
  refused([](Json& b) { b["gmm"]["space"] = "state"; }, "/gmm/space");
  refused([](Json& b) { b.erase("kde"); }, "missing key \"kde\"");
  // A mixture squeezed onto the line x = -y through the corner (0, 0) has almost no mass in the
  // box: the gmm sampler would redraw for ever, so the reader refuses it.
  refused(
      [](Json& b) {
        Json& comps = b["gmm"]["components"];
        comps = Json::array({comps[0]});
        comps[0]["weight"] = 1.0;
        comps[0]["mean"] = {0.0, 0.0};
        comps[0]["covariance"] = {{1.0, -0.999999999999}, {-0.999999999999, 1.0}};
      },
      "/gmm/components: only ");
  refused([](Json& b) { b["format"] = "rrtbench-distribution/9"; }, "/format");
  // A distribution without a mixture reads, and its gmm sampler says what is missing.
  Json no_gmm = Json::parse(j.dump());
  no_gmm.erase("gmm");
  const Distribution plain = distribution_from_json(no_gmm, "f.json", scenario_of(space));
  EXPECT_FALSE(has_gmm(plain));
  EXPECT_THROW(sampler_spec("gmm").make({&space, {}, 0.05, &plain, Json::object()}), std::invalid_argument);
  EXPECT_NO_THROW(sampler_spec("kde").make({&space, {}, 0.05, &plain, Json::object()}));
}

TEST(DistributionFile, TheCommittedDistributionsCarryTheirFits) {
  for (int t : {1, 5}) {  // (refitting all five takes seconds)
    const Scenario sc = testing::load_or_die("scenarios/task" + std::to_string(t) + ".json");
    const Distribution d = load_distribution_file(testing::source_path("results/distributions/task" + std::to_string(t) + ".json"), sc);
    ASSERT_TRUE(has_gmm(d)) << "task " << t;
    // The fit stored is the fit of these samples (the gmm learner's fit is deterministic).
    Distribution refit = d;
    fit_learners(refit, sc.space, builtin_learners());
    ASSERT_EQ(gmm_of(refit).mixture.components.size(), gmm_of(d).mixture.components.size()) << "task " << t;
    for (std::size_t c = 0; c < gmm_of(d).mixture.components.size(); ++c)
      for (int i = 0; i < d.dim; ++i) EXPECT_NEAR(gmm_of(refit).mixture.components[c].mean[i], gmm_of(d).mixture.components[c].mean[i], 1e-9);
  }
}

// reproduce and batch keep one sampler per worker for many runs: every registered sampler must then
// give each run what a new sampler would (Halton's index and scramble restart at begin_run).
TEST(EverySampler, ReusedForAnotherRunGivesWhatANewOneWould) {
  const Scenario sc = testing::load_or_die("scenarios/task1.json");
  const Distribution d = load_distribution_file(testing::source_path("results/distributions/task1.json"), sc);
  const ScenarioSetup setup = build_setup(sc);
  Problem problem = setup.problem(sc);
  problem.max_iterations = 1500;
  for (const auto& [name, spec] : builtin_samplers()) {
    const SamplerInputs in{&sc.space, sc.goal, sc.planner.goal_bias, spec.needs_distribution ? &d : nullptr, Json::object()};
    Rrt rrt(problem);
    std::vector<PlanOutcome> fresh;
    std::vector<std::uint64_t> fresh_trees;
    for (std::uint64_t seed : {11, 12}) {
      auto sampler = spec.make(in);
      Rng rng(seed);
      fresh.push_back(rrt.plan(sc.start, *sampler, rng));
      fresh_trees.push_back(testing::tree_hash(rrt.tree()));
    }
    auto reused = spec.make(in);
    for (int k : {1, 0, 1}) {  // another run first, then the same run again
      Rng rng(11 + static_cast<std::uint64_t>(k));
      SCOPED_TRACE(name + ", seed " + std::to_string(11 + k));
      testing::expect_same_run(rrt.plan(sc.start, *reused, rng), fresh[static_cast<std::size_t>(k)]);
      EXPECT_EQ(testing::tree_hash(rrt.tree()), fresh_trees[static_cast<std::size_t>(k)]);
    }
  }
}

}  // namespace
}  // namespace rrtbench
