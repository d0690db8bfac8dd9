#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/random.h"
#include "core/seeding.h"
#include "core/stats.h"

namespace rrtbench {
namespace {

TEST(Stats, WilsonIntervalMatchesPublishedValues) {
  // Reference values from the closed form (Wilson 1927), z = 1.959964.
  const Interval half = wilson_interval(5, 10);
  EXPECT_NEAR(half.estimate, 0.5, 1e-15);
  EXPECT_NEAR(half.lower, 0.236593, 1e-6);
  EXPECT_NEAR(half.upper, 0.763407, 1e-6);
  const Interval none = wilson_interval(0, 10);
  EXPECT_EQ(none.lower, 0.0);
  EXPECT_NEAR(none.upper, 0.277533, 1e-6);  // z^2 / (n + z^2)
  const Interval all = wilson_interval(20, 20);
  EXPECT_NEAR(all.lower, 0.838875, 1e-6);
  EXPECT_EQ(all.upper, 1.0);
  const Interval empty = wilson_interval(0, 0);
  EXPECT_EQ(empty.lower, 0.0);
  EXPECT_EQ(empty.upper, 1.0);
}

TEST(Stats, WilsonIntervalHoldsItsEstimateAtTheEnds) {
  for (int n : {1, 7, 200, 10000}) {
    const Interval none = wilson_interval(0, n), all = wilson_interval(n, n);
    EXPECT_EQ(none.lower, 0.0) << n;  // not 1.7e-18 above the estimate 0
    EXPECT_GT(none.upper, 0.0) << n;
    EXPECT_EQ(all.upper, 1.0) << n;
    EXPECT_LT(all.lower, 1.0) << n;
    for (int k = 0; k <= n; k += std::max(1, n / 13)) {
      const Interval i = wilson_interval(k, n);
      EXPECT_LE(i.lower, i.estimate) << k << "/" << n;
      EXPECT_GE(i.upper, i.estimate) << k << "/" << n;
    }
  }
}

TEST(Stats, ProportionDifferenceMatchesNewcombesExample) {
  // Newcombe (1998), Statistics in Medicine 17:873, Table II, example (a): 56/70 vs 48/80,
  // method 10 gives 0.0524 to 0.3339.
  const Interval d = proportion_difference_interval(56, 70, 48, 80);
  EXPECT_NEAR(d.estimate, 0.2, 1e-12);
  EXPECT_NEAR(d.lower, 0.0524, 5e-5);
  EXPECT_NEAR(d.upper, 0.3339, 5e-5);
  // Swapping the samples mirrors the interval.
  const Interval r = proportion_difference_interval(48, 80, 56, 70);
  EXPECT_NEAR(r.lower, -d.upper, 1e-12);
  EXPECT_NEAR(r.upper, -d.lower, 1e-12);
  // Example (d), a boundary case: 0/10 vs 0/20 gives -0.1611 to 0.2775.
  const Interval z = proportion_difference_interval(0, 10, 0, 20);
  EXPECT_NEAR(z.lower, -0.1611, 5e-5);
  EXPECT_NEAR(z.upper, 0.2775, 5e-5);
}

// The 0.975 quantiles: exact closed forms where they exist (df 1: tan(0.475 pi); df 2:
// (2p - 1) / sqrt(2p(1 - p))), the published table elsewhere (NIST/SEMATECH e-Handbook of
// Statistical Methods, table 1.3.6.7.2, three decimals), and the normal's to 16 digits.
TEST(Stats, QuantilesAreThePublishedValues) {
  EXPECT_NEAR(student_t95(1), std::tan(0.475 * std::numbers::pi), 1e-12);
  EXPECT_NEAR(student_t95(2), 0.95 / std::sqrt(2.0 * 0.975 * 0.025), 1e-12);
  const std::pair<int, double> table[] = {{3, 3.182},  {5, 2.571},  {9, 2.262},   {10, 2.228},
                                          {30, 2.042}, {60, 2.000}, {100, 1.984}, {1000, 1.962}};
  for (const auto& [df, t] : table) EXPECT_NEAR(student_t95(df), t, 5e-4) << "df " << df;
  EXPECT_NEAR(normal_z95(), 1.959963984540054, 1e-15);
  EXPECT_NEAR(student_t95(10'000'000), normal_z95(), 1e-6);  // t tends to the normal
  EXPECT_THROW(student_t95(0), std::invalid_argument);
}

TEST(Stats, MeanIntervalUsesStudentT) {
  const Interval i = mean_interval({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(i.estimate, 2.0);
  EXPECT_NEAR(i.upper - i.estimate, 4.302652729749464 / std::sqrt(3.0), 1e-9);  // t(2), sd = 1
  EXPECT_NEAR(i.estimate - i.lower, i.upper - i.estimate, 1e-12);
  const Interval one = mean_interval({7.0});
  EXPECT_EQ(one.lower, 7.0);
  EXPECT_EQ(one.upper, 7.0);
  EXPECT_TRUE(std::isnan(mean_interval({}).estimate));
}

TEST(Stats, MeanIntervalCoversTheTrueMeanAboutNinetyFivePercentOfTheTime) {
  Rng rng(21);
  int covered = 0;
  constexpr int kExperiments = 4000;
  for (int e = 0; e < kExperiments; ++e) {
    std::vector<double> v;
    for (int k = 0; k < 40; ++k) v.push_back(rng.uniform01());  // true mean 0.5
    const Interval i = mean_interval(v);
    covered += i.lower <= 0.5 && 0.5 <= i.upper;
  }
  // Binomial sd of the coverage over 4000 experiments is 0.0034.
  EXPECT_NEAR(covered / double(kExperiments), 0.95, 0.015);
}

RunIdentity id(std::string_view task, std::string_view sampler, std::uint64_t query, std::uint64_t trial) {
  return RunIdentity{.task = task, .sampler = sampler, .query = query, .trial = trial};
}

// The size a decisive rerun needs: against a brute-force scan of n, and closed-form cases.
TEST(Stats, SamplesToDecideIsTheFirstSizeWhoseIntervalExcludesZero) {
  // mean 1, sd 1: n = 6 gives 2.571 / sqrt(6) = 1.05 > 1, n = 7 gives 2.447 / sqrt(7) = 0.92.
  EXPECT_EQ(samples_to_decide(1.0, 1.0, 1000), 7);
  EXPECT_EQ(samples_to_decide(-1.0, 1.0, 1000), 7);  // either sign
  EXPECT_EQ(samples_to_decide(0.0, 1.0, 1000), -1);   // no effect is never decided
  EXPECT_EQ(samples_to_decide(1.0, 0.0, 1000), 2);    // no spread: decided at once
  EXPECT_EQ(samples_to_decide(0.01, 1.0, 1000), -1);  // needs about 38,000
  EXPECT_EQ(samples_to_decide(1.0, NAN, 1000), -1);
  for (double mean : {0.02, 0.1, 0.37, 2.5})
    for (double sd : {0.05, 0.5, 3.0}) {
      long long brute = -1;
      for (long long n = 2; n <= 200000 && brute < 0; ++n)
        if (student_t95(static_cast<int>(n - 1)) * sd / std::sqrt(static_cast<double>(n)) < mean) brute = n;
      EXPECT_EQ(samples_to_decide(mean, sd, 200000), brute) << mean << " " << sd;
    }
}

TEST(Seeding, RunSeedDependsOnEveryPartAndNothingElse) {
  const std::uint64_t s = run_seed(1, id("task1", "uniform", 3, 4));
  EXPECT_EQ(s, run_seed(1, id("task1", "uniform", 3, 4)));
  EXPECT_NE(s, run_seed(2, id("task1", "uniform", 3, 4)));
  EXPECT_NE(s, run_seed(1, id("task2", "uniform", 3, 4)));
  EXPECT_NE(s, run_seed(1, id("task1", "goal-bias", 3, 4)));
  EXPECT_NE(s, run_seed(1, id("task1", "uniform", 4, 3)));
  EXPECT_NE(s, run_seed(1, id("task1", "uniform", 3, 5)));
  EXPECT_LT(s, 1ULL << 63);
}

TEST(Seeding, ThePapersPlannerOnTheBaseVariantKeepsTheSeedsOfBeforePlannersExisted) {
  // The value run_seed(1, "task1", "uniform", 3, 4) had when a seed was (task, sampler, query,
  // trial) only; committed results and the quick baseline depend on it.
  EXPECT_EQ(run_seed(1, id("task1", "uniform", 3, 4)), run_seed(1, RunIdentity{"task1", "base", "rrt", "uniform", 3, 4}));
  RunIdentity sst = id("task1", "uniform", 3, 4);
  sst.planner = "sst";
  RunIdentity variant = id("task1", "uniform", 3, 4);
  variant.variant = "dt0.25";
  const std::uint64_t rrt = run_seed(1, id("task1", "uniform", 3, 4));
  EXPECT_NE(run_seed(1, sst), rrt);
  EXPECT_NE(run_seed(1, variant), rrt);
  EXPECT_NE(run_seed(1, variant), run_seed(1, sst));
  sst.variant = "dt0.25";
  EXPECT_NE(run_seed(1, sst), run_seed(1, variant));
}

}  // namespace
}  // namespace rrtbench
