// The learned distributions (core/distribution.h), the bin draws (core/samplers/discrete_draw.h)
// and the C-PDF / C*-PDF samplers.
//
// Goodness of fit: Pearson's chi-square over the non-empty bins, df = (non-empty bins) - 1,
// compared with the p = 0.001 critical value from the Wilson-Hilferty approximation
//     chi2_{0.999}(k) ~= k (1 - 2/(9k) + z sqrt(2/(9k)))^3,   z = 3.0902323 (the N(0,1) 0.999
// quantile); it is within 1% of the exact quantile for k >= 9 (k = 9: 28.06 vs 27.88; k = 49:
// 85.4 vs 85.35). Every test has a fixed seed, so a pass is deterministic; the critical value
// says how surprising the fixed draw would be if the method were wrong. Bins that must be empty
// are checked separately: a single draw there fails the test.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <new>
#include <numbers>
#include <set>

#include <unistd.h>

#include "test_support.h"
#include "core/distribution.h"
#include "core/distribution_file.h"
#include "core/samplers/custom_joint_sampler.h"
#include "core/samplers/custom_sampler.h"
#include "core/samplers/discrete_draw.h"
#include "core/samplers/sampler_registry.h"
#include "tests/learned_sections.h"

#include "allocation_counter.h"

namespace rrtbench {
namespace {

constexpr double kZ999 = 3.090232306167813;

double chi2_critical_999(int df) {
  const double k = df;
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + kZ999 * std::sqrt(a), 3.0);
}

TEST(ChiSquareCritical, WilsonHilfertyIsCloseToTheExactQuantiles) {
  // Exact 0.999 quantiles (tables): df 1: 10.828, 9: 27.877, 49: 85.351, 99: 148.230.
  EXPECT_NEAR(chi2_critical_999(9), 27.877, 0.25);
  EXPECT_NEAR(chi2_critical_999(49), 85.351, 0.25);
  EXPECT_NEAR(chi2_critical_999(99), 148.230, 0.25);
}

/// Pearson chi-square of observed counts against probabilities p (same index), summed over
/// p > 0; sets *df to (number of p > 0) - 1 and *impossible to the draws where p == 0.
double chi_square(const std::vector<std::uint64_t>& observed, const std::vector<double>& p,
                  int* df, std::uint64_t* impossible) {
  std::uint64_t n = 0;
  for (auto o : observed) n += o;
  double chi2 = 0.0;
  int k = 0;
  *impossible = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] == 0.0) {
      *impossible += observed[i];
      continue;
    }
    const double e = p[i] * static_cast<double>(n);
    chi2 += (static_cast<double>(observed[i]) - e) * (static_cast<double>(observed[i]) - e) / e;
    ++k;
  }
  *df = k - 1;
  return chi2;
}

// Two-sample chi-square (homogeneity) for equal totals: sum (a - b)^2 / (a + b).
double chi_square_two_sample(const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b,
                             int* df) {
  double chi2 = 0.0;
  int k = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double s = static_cast<double>(a[i] + b[i]);
    if (s == 0.0) continue;
    const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
    chi2 += d * d / s;
    ++k;
  }
  *df = k - 1;
  return chi2;
}

StateSpace car_space() { return testing::task1_space(); }

// Task 5's 6-D state space.
StateSpace bicycle_space() {
  StateSpace s;
  s.dim = 6;
  s.names = {"x_m", "y_m", "theta_rad", "vx_mps", "vy_mps", "r_radps"};
  s.is_angle = {false, false, true, false, false, false};
  s.lower = {0.0, 0.0, -std::numbers::pi, 0.0, -0.2, -0.5};
  s.upper = {1.2, 5.0, std::numbers::pi, 0.5, 0.2, 0.5};
  return s;
}

Scenario scenario_for(const StateSpace& space, std::string name = "task-test",
                      std::uint64_t hash = 0x0123456789abcdefULL) {
  Scenario s;
  s.name = std::move(name);
  s.content_hash = hash;
  s.space = space;
  return s;
}

// S shaped like X_path: a few noisy paths through the state space (not uniform, correlated).
std::vector<State> path_like_samples(const StateSpace& space, int paths, int per_path,
                                     std::uint64_t seed) {
  Rng rng(seed);
  std::vector<State> out;
  for (int p = 0; p < paths; ++p) {
    State a{}, b{};
    for (int i = 0; i < space.dim; ++i) {
      a[i] = 0.1 + 0.2 * rng.uniform01();
      b[i] = 0.7 + 0.2 * rng.uniform01();
    }
    for (int k = 0; k < per_path; ++k) {
      const double t = (k + 0.5) / per_path;
      State s{};
      for (int i = 0; i < space.dim; ++i) {
        double r = a[i] + t * (b[i] - a[i]) + 0.04 * (rng.uniform01() - 0.5);
        r = std::clamp(r, 0.0, 1.0);
        s[i] = space.lower[i] + r * (space.upper[i] - space.lower[i]);
        s[i] = std::clamp(s[i], space.lower[i], space.upper[i]);
      }
      out.push_back(s);
    }
  }
  return out;
}

// A scratch directory of its own per test process, removed with everything in it at the end.
class ScratchDir {
 public:
  ScratchDir()
      : dir_(std::filesystem::temp_directory_path() /
             ("rrtbench_distribution_test_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string dir() const { return dir_.string(); }

 private:
  std::filesystem::path dir_;
};

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::vector<double> normalised(const StateSpace& space, const State& s) {
  std::vector<double> r(static_cast<std::size_t>(space.dim));
  for (int i = 0; i < space.dim; ++i) r[i] = (s[i] - space.lower[i]) / (space.upper[i] - space.lower[i]);
  return r;
}

// -------------------------------------------------------------------------------------------
// Building a distribution
// -------------------------------------------------------------------------------------------

TEST(Distribution, NormalisesWithEquation10) {
  StateSpace space;
  space.dim = 2;
  space.names = {"a", "b"};
  space.is_angle = {false, false};
  space.lower = {0.0, -1.0};
  space.upper = {2.0, 3.0};
  const Distribution d = make_distribution("t", 7, space, {{0.5, 0.0}, {2.0, 3.0}, {0.0, -1.0}, {1.9, 2.2}}, 10, 4);
  // r = (s - L) / (U - L): (0.5 - 0) / 2 = 0.25, (0 + 1) / 4 = 0.25, ...
  EXPECT_DOUBLE_EQ(d.normalised[0][0], 0.25);
  EXPECT_DOUBLE_EQ(d.normalised[0][1], 0.25);
  EXPECT_EQ(d.normalised[1][0], 1.0);
  EXPECT_EQ(d.normalised[1][1], 1.0);
  EXPECT_EQ(d.normalised[2][0], 0.0);
  EXPECT_EQ(d.normalised[2][1], 0.0);
  EXPECT_DOUBLE_EQ(d.normalised[3][0], 0.95);
  EXPECT_DOUBLE_EQ(d.normalised[3][1], 0.8);
  EXPECT_EQ(d.normalised[0][2], 0.0);  // past dim
  // Bins of 10: 0.25 -> 2, 1 -> 9 (upper bound: last bin), 0 -> 0, 0.95 -> 9; 0.8 -> 8.
  EXPECT_EQ(histograms_of(d).counts[0], (std::vector<std::uint64_t>{1, 0, 1, 0, 0, 0, 0, 0, 0, 2}));
  EXPECT_EQ(histograms_of(d).counts[1], (std::vector<std::uint64_t>{1, 0, 1, 0, 0, 0, 0, 0, 1, 1}));
  // Joint, 4 bins, first coordinate most significant: (0.25, 0.25) -> (1, 1) -> 5,
  // (1, 1) -> (3, 3) -> 15, (0, 0) -> 0, (0.95, 0.8) -> (3, 3) -> 15.
  EXPECT_EQ(joint_of(d).cells, (std::vector<JointCell>{{0, 1}, {5, 1}, {15, 2}}));
  EXPECT_EQ(d.joint_cell_count(), 16u);
  int b[kMaxStateDim];
  decode_joint_cell(5, 2, 4, b);
  EXPECT_EQ(b[0], 1);
  EXPECT_EQ(b[1], 1);
  decode_joint_cell(14, 2, 4, b);
  EXPECT_EQ(b[0], 3);
  EXPECT_EQ(b[1], 2);
  EXPECT_EQ(joint_cell_of(State{0.5, 0.99}, 2, 4), 2u * 4 + 3);
}

TEST(Distribution, BinRule) {
  EXPECT_EQ(bin_of(0.0, 10), 0);
  EXPECT_EQ(bin_of(0.0999, 10), 0);
  EXPECT_EQ(bin_of(0.1, 10), 1);  // 0.1 * 10 == 1 exactly in doubles
  EXPECT_EQ(bin_of(0.5, 10), 5);
  EXPECT_EQ(bin_of(std::nextafter(1.0, 0.0), 10), 9);
  EXPECT_EQ(bin_of(1.0, 10), 9);  // exactly on the upper bound: the last bin
  EXPECT_EQ(bin_of(1.0, 1), 0);
  EXPECT_THROW(bin_of(-1e-300, 10), std::invalid_argument);
  EXPECT_THROW(bin_of(std::nextafter(1.0, 2.0), 10), std::invalid_argument);
  EXPECT_THROW(bin_of(std::nan(""), 10), std::invalid_argument);
  EXPECT_THROW(bin_of(0.5, 0), std::invalid_argument);
}

TEST(Distribution, ProbabilitiesSumToOne) {
  const StateSpace space = car_space();
  const Distribution d = make_distribution("t", 1, space, path_like_samples(space, 7, 77, 5), 10, 10);
  EXPECT_EQ(d.m(), 539u);
  for (int i = 0; i < space.dim; ++i) {
    double sum = 0.0;
    std::uint64_t count = 0;
    for (double p : histograms_of(d).probabilities(i)) sum += p;
    for (auto c : histograms_of(d).counts[i]) count += c;
    EXPECT_NEAR(sum, 1.0, 1e-12) << space.names[i];
    EXPECT_EQ(count, d.m());
  }
  double sum = 0.0;
  std::uint64_t count = 0;
  for (double p : joint_of(d).probabilities()) sum += p;
  for (const JointCell& c : joint_of(d).cells) count += c.count;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_EQ(count, d.m());
  for (std::size_t k = 1; k < joint_of(d).cells.size(); ++k) EXPECT_LT(joint_of(d).cells[k - 1].cell, joint_of(d).cells[k].cell);
  for (const JointCell& c : joint_of(d).cells) EXPECT_GT(c.count, 0u);
}

TEST(Distribution, AllSamplesOfADimensionInOneBin) {
  const StateSpace space = car_space();
  std::vector<State> s;
  Rng rng(3);
  for (int k = 0; k < 100; ++k)
    s.push_back({0.2 * 1.8 + rng.uniform(0.0, 0.1 * 1.8 * 0.999), rng.uniform(0.0, 1.125),
                 rng.uniform(-3.0, 3.0)});
  const Distribution d = make_distribution("t", 1, space, s, 10, 10);
  EXPECT_EQ(histograms_of(d).counts[0], (std::vector<std::uint64_t>{0, 0, 100, 0, 0, 0, 0, 0, 0, 0}));
  const std::vector<double> p = histograms_of(d).probabilities(0);
  EXPECT_EQ(p[2], 1.0);
  for (int b = 0; b < 10; ++b)
    if (b != 2) {
      EXPECT_EQ(p[b], 0.0);
    }
}

TEST(Distribution, SampleOnTheUpperBoundIsInTheLastBin) {
  const StateSpace space = car_space();
  const Distribution d =
      make_distribution("t", 1, space, {{1.8, 1.125, std::numbers::pi}, {0.0, 0.0, -std::numbers::pi}}, 10, 10);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(histograms_of(d).counts[i][9], 1u) << space.names[i];
    EXPECT_EQ(histograms_of(d).counts[i][0], 1u) << space.names[i];
  }
  EXPECT_EQ(joint_of(d).cells, (std::vector<JointCell>{{0, 1}, {999, 1}}));
}

TEST(Distribution, RejectsBadInput) {
  const StateSpace space = car_space();
  try {
    make_distribution("t", 1, space, {}, 10, 10);
    FAIL() << "empty S accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "S is empty: no successful construction run");
  }
  try {
    make_distribution("t", 1, space, {{0.5, 0.5, 0.0}, {0.5, 1.2, 0.0}}, 10, 10);
    FAIL() << "sample outside the bounds accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sample 1: coordinate y_m = 1.2 is outside"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(make_distribution("t", 1, space, {{std::nan(""), 0.5, 0.0}}, 10, 10), std::invalid_argument);
  EXPECT_THROW(make_distribution("t", 1, space, {{0.5, 0.5, 0.0, 1.0}}, 10, 10), std::invalid_argument);
  EXPECT_THROW(make_distribution("t", 1, space, {{0.5, 0.5, 0.0}}, 0, 10), std::invalid_argument);
  EXPECT_THROW(make_distribution("t", 1, space, {{0.5, 0.5, 0.0}}, 10, 0), std::invalid_argument);
  EXPECT_THROW(make_distribution("t", 1, bicycle_space(), {{0.5, 0.5, 0.0}}, 10, 500), std::invalid_argument)
      << "500^6 > 2^53 cells";
}

// -------------------------------------------------------------------------------------------
// Files
// -------------------------------------------------------------------------------------------

void expect_same(const Distribution& a, const Distribution& b) {
  EXPECT_EQ(a.scenario, b.scenario);
  EXPECT_EQ(a.scenario_hash, b.scenario_hash);
  EXPECT_EQ(a.dim, b.dim);
  EXPECT_EQ(a.names, b.names);
  EXPECT_EQ(a.lower, b.lower);
  EXPECT_EQ(a.upper, b.upper);
  EXPECT_EQ(a.bins, b.bins);
  EXPECT_EQ(a.joint_bins, b.joint_bins);
  EXPECT_EQ(a.samples, b.samples);  // bit-exact: JSON numbers round-trip doubles
  EXPECT_EQ(a.normalised, b.normalised);
  EXPECT_EQ(histograms_of(a).counts, histograms_of(b).counts);
  EXPECT_EQ(joint_of(a).cells, joint_of(b).cells);
  EXPECT_EQ(bandwidth_of(a), bandwidth_of(b));
}

struct FileFixture {
  StateSpace space = car_space();
  Scenario scenario = scenario_for(space);
  OrderedJson info = {{"tests", 20}, {"successes", 8}, {"seed", 1}};
  Distribution d = make_distribution(scenario.name, scenario.content_hash, space,
                                     path_like_samples(space, 4, 30, 11), 10, 7);
  Json json() const { return Json::parse(distribution_to_json(d, info).dump()); }
  // The message distribution_from_json throws for j (fails the test when it does not throw).
  std::string error(const Json& j, const Scenario& expected) const {
    try {
      distribution_from_json(j, "dist.json", expected);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for " << j.dump().substr(0, 200);
    return "";
  }
  std::string error(const Json& j) const { return error(j, scenario); }
};

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "message: " << (haystack)

TEST(DistributionFile, RoundTrip) {
  FileFixture f;
  const OrderedJson written = distribution_to_json(f.d, f.info);
  EXPECT_EQ(written["format"], "rrtbench-distribution/2");
  EXPECT_EQ(written["scenario_hash"], "0123456789abcdef");
  EXPECT_EQ(written["m"], 120);
  std::vector<std::string> keys;
  for (const auto& [k, v] : written.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"format", "scenario", "scenario_hash", "state_names", "lower", "upper",
                                            "bins", "joint_bins", "m", "collection", "samples", "normalised",
                                            "histograms", "joint", "kde"}));
  const ScratchDir scratch;
  const std::string path = scratch.path("round_trip.json");
  write_text(path, written.dump(2));
  const Distribution back = load_distribution_file(path, f.scenario);
  expect_same(back, f.d);
  EXPECT_EQ(Json::parse(back.collection.dump()), Json::parse(f.info.dump()));
  // And again: writing what was read gives the same document.
  EXPECT_EQ(Json::parse(distribution_to_json(back).dump()), Json::parse(written.dump()));
}

TEST(DistributionFile, TheCommittedDistributionsRewriteTheSame) {
  // Every learner writes its section as the file holds it, in the file's order. (Not byte for
  // byte: reading keeps "collection" and the gmm's "fit" as parsed, keys sorted.)
  for (const char* dir : {"results/distributions/", "results/transfer/distributions/"})
    for (int t = 1; t <= 5; ++t) {
      const std::string file = std::string(dir) + "task" + std::to_string(t) + ".json";
      const Scenario sc = testing::load_or_die("scenarios/task" + std::to_string(t) + ".json");
      const Distribution d = load_distribution_file(testing::source_path(file), sc);
      const OrderedJson rewritten = distribution_to_json(d);
      const OrderedJson stored = OrderedJson::parse(testing::read_source_file(file));
      std::vector<std::string> keys, stored_keys;
      for (const auto& item : rewritten.items()) keys.push_back(item.key());
      for (const auto& item : stored.items()) stored_keys.push_back(item.key());
      EXPECT_EQ(keys, stored_keys) << file;
      EXPECT_TRUE(Json::parse(rewritten.dump()) == Json::parse(stored.dump())) << file;
    }
}

TEST(DistributionFile, RejectsAnotherScenario) {
  FileFixture f;
  const std::string by_name = f.error(f.json(), scenario_for(f.space, "task2", f.scenario.content_hash));
  EXPECT_CONTAINS(by_name, "dist.json: written for scenario task-test (hash 0123456789abcdef), not for task2 "
                           "(hash 0123456789abcdef)");
  const std::string by_hash = f.error(f.json(), scenario_for(f.space, "task-test", 0xfeed));
  EXPECT_CONTAINS(by_hash, "dist.json: written for scenario task-test (hash 0123456789abcdef), not for "
                           "task-test (hash 000000000000feed)");
  StateSpace other = f.space;
  other.upper[0] = 2.0;
  EXPECT_CONTAINS(f.error(f.json(), scenario_for(other)), "state bounds");
  other = f.space;
  other.names[2] = "heading_rad";
  EXPECT_CONTAINS(f.error(f.json(), scenario_for(other)), "state names (x_m, y_m, theta_rad) differ");
}

TEST(DistributionFile, RejectsInconsistentContent) {
  FileFixture f;
  Json j = f.json();
  j["m"] = 119;
  EXPECT_CONTAINS(f.error(j), "dist.json: /m: m is 119 but there are 120 samples");

  j = f.json();
  j["histograms"][1][4] = j["histograms"][1][4].get<int>() + 1;
  EXPECT_CONTAINS(f.error(j), "dist.json: /histograms/1/4: histogram of y_m, bin 4 is");

  j = f.json();
  j["joint"][3][1] = j["joint"][3][1].get<int>() + 1;
  EXPECT_CONTAINS(f.error(j), "dist.json: /joint/3: joint histogram disagrees with the samples");

  j = f.json();
  j["joint"].erase(j["joint"].size() - 1);
  EXPECT_CONTAINS(f.error(j), "joint histogram disagrees with the samples");

  // A sample moved to another bin: its stored normalisation no longer fits, and with that
  // fixed, neither do the histograms.
  j = f.json();
  const double x = j["samples"][5][0].get<double>();
  const double moved = x < 0.9 ? 1.7 : 0.1;
  j["samples"][5][0] = moved;
  EXPECT_CONTAINS(f.error(j), "dist.json: /normalised/5/0: is ");
  j["normalised"][5][0] = moved / 1.8;
  EXPECT_CONTAINS(f.error(j), "dist.json: /histograms/0/");

  j = f.json();
  j["samples"][5][1] = 99.0;
  EXPECT_CONTAINS(f.error(j), "sample 5: coordinate y_m = 99.0 is outside its bounds");

  j = f.json();
  j["samples"][5] = {0.1, 0.2};
  EXPECT_CONTAINS(f.error(j), "dist.json: /samples/5: expected 3 numbers, found 2");

  j = f.json();
  j["m"] = 0;
  j["samples"] = Json::array();
  EXPECT_CONTAINS(f.error(j), "dist.json: S is empty: no successful construction run");
}

TEST(DistributionFile, RejectsWrongShape) {
  FileFixture f;
  Json j = f.json();
  j["format"] = "rrtbench-distribution/3";
  EXPECT_CONTAINS(f.error(j), "dist.json: /format: format is \"rrtbench-distribution/3\", expected");
  // A /1 file, written before the fitted densities, still reads (without "kde": it is derived).
  Json v1 = f.json();
  v1["format"] = "rrtbench-distribution/1";
  EXPECT_CONTAINS(f.error(v1), "dist.json: /kde: unknown key \"kde\"");
  v1.erase("kde");
  const Distribution old = distribution_from_json(v1, "dist.json", f.scenario);
  EXPECT_EQ(bandwidth_of(old), bandwidth_of(f.d));
  EXPECT_FALSE(has_gmm(old));
  j.erase("format");
  EXPECT_CONTAINS(f.error(j), "dist.json: missing key \"format\"");
  EXPECT_CONTAINS(f.error(Json::array()), "dist.json: expected a distribution object, found an array");

  j = f.json();
  j.erase("joint_bins");
  EXPECT_CONTAINS(f.error(j), "dist.json: missing key \"joint_bins\"");
  j = f.json();
  j["bins"] = "10";
  EXPECT_CONTAINS(f.error(j), "dist.json: /bins: expected an integer, found a string");
  j = f.json();
  j["collection"] = 3;
  EXPECT_CONTAINS(f.error(j), "dist.json: /collection: expected an object, found a number");
  j = f.json();
  j["scenario_hash"] = "12345";
  EXPECT_CONTAINS(f.error(j), "dist.json: /scenario_hash: expected 16 hexadecimal digits");
  j = f.json();
  j["histogram"] = Json::array();
  EXPECT_CONTAINS(f.error(j), "dist.json: /histogram: unknown key \"histogram\"");
  j = f.json();
  j["normalised"][2][1] = 0.5;
  EXPECT_CONTAINS(f.error(j), "dist.json: /normalised/2/1: is 0.5 but eq. 10 of the sample gives");
}

TEST(DistributionFile, MissingAndMalformedFiles) {
  FileFixture f;
  const ScratchDir scratch;
  const std::string missing = scratch.path("does_not_exist.json");
  try {
    load_distribution_file(missing, f.scenario);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_CONTAINS(e.what(), missing + ": cannot open file: No such file or directory");
  }
  const std::string bad = scratch.path("malformed.json");
  write_text(bad, "{\"format\": \"rrtbench-distribution/1\",\n \"m\": 3,,}");
  try {
    load_distribution_file(bad, f.scenario);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_CONTAINS(e.what(), bad + ": invalid JSON at line 2, column");
  }
  const std::string empty = scratch.path("empty.json");
  write_text(empty, "");
  EXPECT_THROW(load_distribution_file(empty, f.scenario), std::runtime_error);
  try {
    load_distribution_file(scratch.dir(), f.scenario);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_CONTAINS(e.what(), "is a directory");
  }
}

// -------------------------------------------------------------------------------------------
// Drawing a bin
// -------------------------------------------------------------------------------------------

TEST(DiscreteDraw, UniformBelowIsUniform) {
  Rng rng(1);
  EXPECT_EQ(uniform_below(rng, 1), 0u);
  std::vector<std::uint64_t> counts(7, 0);
  constexpr int kN = 700000;
  for (int k = 0; k < kN; ++k) ++counts[uniform_below(rng, 7)];
  int df;
  std::uint64_t impossible;
  const double chi2 = chi_square(counts, std::vector<double>(7, 1.0 / 7), &df, &impossible);
  EXPECT_LT(chi2, chi2_critical_999(df));
  // Near 2^64 the rejection of the low range matters; the result must stay below n.
  const std::uint64_t big = (std::uint64_t{1} << 63) + 12345;
  for (int k = 0; k < 1000; ++k) ASSERT_LT(uniform_below(rng, big), big);
}

TEST(DiscreteDraw, DrawMethodNames) {
  EXPECT_EQ(parse_draw_method("alias"), DrawMethod::kAlias);
  EXPECT_EQ(parse_draw_method("rejection"), DrawMethod::kRejection);
  EXPECT_FALSE(parse_draw_method("Alias"));
  EXPECT_STREQ(draw_method_name(DrawMethod::kRejection), "rejection");
}

TEST(DiscreteDraw, RejectsEmptyAndUnsortedInput) {
  const std::vector<std::uint64_t> zeros(5, 0);
  EXPECT_THROW(DiscreteDraw::from_dense(zeros, DrawMethod::kAlias), std::invalid_argument);
  EXPECT_THROW(DiscreteDraw::from_dense({}, DrawMethod::kRejection), std::invalid_argument);
  const std::vector<DiscreteDraw::Entry> unsorted = {{5, 1}, {3, 1}};
  EXPECT_THROW(DiscreteDraw::from_sparse(10, unsorted, DrawMethod::kAlias), std::invalid_argument);
  const std::vector<DiscreteDraw::Entry> outside = {{3, 1}, {10, 1}};
  EXPECT_THROW(DiscreteDraw::from_sparse(10, outside, DrawMethod::kAlias), std::invalid_argument);
  const std::vector<std::uint64_t> none;
  EXPECT_THROW(AliasTable{none}, std::invalid_argument);
}

TEST(DiscreteDraw, RejectionRefusesAHistogramThatWouldTakeMinutesPerRun) {
  // 1000 joint bins per coordinate in 3-D: 10^9 cells, a thousand of them non-empty, so about
  // 10^6 proposals per draw. Alias draws the same distribution in O(1) and is still allowed.
  std::vector<DiscreteDraw::Entry> sparse;
  for (std::uint64_t k = 0; k < 1000; ++k) sparse.push_back({k * 999'983, 1});
  try {
    (void)DiscreteDraw::from_sparse(1'000'000'000, sparse, DrawMethod::kRejection);
    FAIL() << "accepted 10^6 expected proposals per draw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("1e+06 proposals per sample"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("alias"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW((void)DiscreteDraw::from_sparse(1'000'000'000, sparse, DrawMethod::kAlias));
  // Either side of the limit of 10^5: 11 and 9 non-empty cells of 10^6.
  std::vector<DiscreteDraw::Entry> few;
  for (std::uint64_t k = 0; k < 11; ++k) few.push_back({k * 1000, 1});
  EXPECT_NO_THROW((void)DiscreteDraw::from_sparse(1'000'000, few, DrawMethod::kRejection));
  few.resize(9);
  EXPECT_THROW((void)DiscreteDraw::from_sparse(1'000'000, few, DrawMethod::kRejection), std::invalid_argument);
}

TEST(DiscreteDraw, SingleNonEmptyBinIsAlwaysDrawn) {
  const std::vector<std::uint64_t> w = {0, 0, 0, 4, 0, 0, 0, 0, 0, 0};
  for (DrawMethod m : {DrawMethod::kAlias, DrawMethod::kRejection}) {
    DiscreteDraw d = DiscreteDraw::from_dense(w, m);
    Rng rng(2);
    for (int k = 0; k < 1000; ++k) ASSERT_EQ(d.draw(rng), 3u);
  }
}

struct FitResult {
  double chi2 = 0.0;
  int df = 0;
  std::uint64_t impossible = 0;
  std::vector<std::uint64_t> counts;
  double acceptance = 0.0;
};

// n draws of d; counts per index of `support` (index -> position).
FitResult fit(DiscreteDraw d, const std::vector<std::uint64_t>& support, const std::vector<double>& p,
              int n, std::uint64_t seed) {
  std::map<std::uint64_t, std::size_t> pos;
  for (std::size_t k = 0; k < support.size(); ++k) pos[support[k]] = k;
  FitResult r;
  r.counts.assign(support.size() + 1, 0);  // last: anything outside the support
  Rng rng(seed);
  for (int k = 0; k < n; ++k) {
    const auto it = pos.find(d.draw(rng));
    ++r.counts[it == pos.end() ? support.size() : it->second];
  }
  std::vector<double> pp = p;
  pp.push_back(0.0);
  r.chi2 = chi_square(r.counts, pp, &r.df, &r.impossible);
  r.acceptance = static_cast<double>(d.draws()) / static_cast<double>(d.proposals());
  return r;
}

TEST(DiscreteDraw, OneDimensionalHistogramFits) {
  // A C-PDF-like 10-bin marginal with empty bins.
  const std::vector<std::uint64_t> w = {5, 0, 12, 30, 7, 1, 0, 20, 3, 22};
  std::vector<std::uint64_t> support;
  std::vector<double> p;
  for (std::size_t i = 0; i < w.size(); ++i) {
    support.push_back(i);
    p.push_back(static_cast<double>(w[i]) / 100.0);
  }
  constexpr int kN = 200000;
  const FitResult alias = fit(DiscreteDraw::from_dense(w, DrawMethod::kAlias), support, p, kN, 21);
  const FitResult rej = fit(DiscreteDraw::from_dense(w, DrawMethod::kRejection), support, p, kN, 22);
  for (const auto* r : {&alias, &rej}) {
    EXPECT_EQ(r->df, 7);
    EXPECT_EQ(r->impossible, 0u) << "drew an empty bin";
    EXPECT_LT(r->chi2, chi2_critical_999(r->df));
  }
  std::printf("1-D, 8 non-empty of 10 bins, %d draws: chi2 alias %.2f, rejection %.2f (df 7, critical %.2f); "
              "rejection acceptance %.4f (expected %.4f)\n",
              kN, alias.chi2, rej.chi2, chi2_critical_999(7), rej.acceptance, 100.0 / (10 * 30.0));
  EXPECT_EQ(alias.acceptance, 1.0);
  // Proposals per draw are geometric with p = sum / (N max) = 1/3.
  const double p_acc = 100.0 / (10 * 30.0);
  EXPECT_NEAR(rej.acceptance, p_acc, 5 * std::sqrt(p_acc * (1 - p_acc) / (kN / p_acc)));
  int df;
  const double two = chi_square_two_sample(alias.counts, rej.counts, &df);
  EXPECT_LT(two, chi2_critical_999(df)) << "alias and rejection disagree";
}

TEST(DiscreteDraw, SparseJointHistogramFits) {
  // A sparse 3-D joint of 10 bins a dimension: ~50 non-empty cells of 1000.
  Rng gen(31);
  std::map<std::uint64_t, std::uint64_t> cells;
  while (cells.size() < 50) cells[uniform_below(gen, 1000)] = 1 + uniform_below(gen, 8);
  std::vector<DiscreteDraw::Entry> entries;
  std::vector<std::uint64_t> support;
  std::uint64_t total = 0, max_w = 0;
  for (auto [c, w] : cells) {
    entries.push_back({c, w});
    support.push_back(c);
    total += w;
    max_w = std::max(max_w, w);
  }
  std::vector<double> p;
  for (auto [c, w] : cells) p.push_back(static_cast<double>(w) / static_cast<double>(total));
  constexpr int kN = 200000;
  const FitResult alias = fit(DiscreteDraw::from_sparse(1000, entries, DrawMethod::kAlias), support, p, kN, 41);
  DiscreteDraw rej_draw = DiscreteDraw::from_sparse(1000, entries, DrawMethod::kRejection);
  const FitResult rej = fit(rej_draw, support, p, kN, 42);
  for (const auto* r : {&alias, &rej}) {
    EXPECT_EQ(r->df, 49);
    EXPECT_EQ(r->impossible, 0u) << "drew an empty cell";
    EXPECT_LT(r->chi2, chi2_critical_999(r->df));
  }
  const double p_acc = static_cast<double>(total) / (1000.0 * static_cast<double>(max_w));
  EXPECT_DOUBLE_EQ(rej_draw.acceptance_probability(), p_acc);
  std::printf("3-D sparse, 50 of 1000 cells, sum %llu, max %llu, %d draws: chi2 alias %.2f, rejection %.2f "
              "(df 49, critical %.2f); rejection acceptance %.5f (expected %.5f)\n",
              static_cast<unsigned long long>(total), static_cast<unsigned long long>(max_w), kN, alias.chi2,
              rej.chi2, chi2_critical_999(49), rej.acceptance, p_acc);
  EXPECT_NEAR(rej.acceptance, p_acc, 5 * std::sqrt(p_acc * (1 - p_acc) / (kN / p_acc)));
  int df;
  const double two = chi_square_two_sample(alias.counts, rej.counts, &df);
  std::printf("alias vs rejection, two-sample chi2 %.2f (df %d, critical %.2f)\n", two, df, chi2_critical_999(df));
  EXPECT_LT(two, chi2_critical_999(df)) << "alias and rejection disagree";
  // The lookup the rejection loop uses.
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const auto it = cells.find(i);
    ASSERT_EQ(rej_draw.weight_of(i), it == cells.end() ? 0u : it->second) << i;
  }
}

// -------------------------------------------------------------------------------------------
// The samplers
// -------------------------------------------------------------------------------------------

struct SamplerFixture {
  StateSpace space = car_space();
  // Marginals of 10 bins, joint of 5 (different on purpose, to catch a mix-up).
  Distribution d = make_distribution("t", 1, space, path_like_samples(space, 6, 90, 17), 10, 5);
  std::unique_ptr<Sampler> build(const std::string& name, DrawMethod m, double mix = 0.0) const {
    return sampler_spec(name).make(
        {&space, State{}, 0.05, &d, Json{{"draw", draw_method_name(m)}, {"uniform_mix", mix}}});
  }
};

TEST(CustomSamplers, CustomMarginalsFitTheHistograms) {
  SamplerFixture f;
  constexpr int kN = 100000;
  for (DrawMethod m : {DrawMethod::kAlias, DrawMethod::kRejection}) {
    auto sampler = f.build("custom", m);
    Rng rng(51);
    std::vector<std::vector<std::uint64_t>> counts(3, std::vector<std::uint64_t>(10, 0));
    for (int k = 0; k < kN; ++k) {
      const State s = sampler->sample(rng);
      ASSERT_TRUE(f.space.contains(s));
      for (int i = 0; i < 3; ++i) {
        ASSERT_GE(s[i], f.space.lower[i]);
        ASSERT_LE(s[i], f.space.upper[i]);
        ++counts[i][bin_of(normalised(f.space, s)[i], 10)];
      }
      ASSERT_EQ(s[3], 0.0);
    }
    for (int i = 0; i < 3; ++i) {
      int df;
      std::uint64_t impossible;
      const double chi2 = chi_square(counts[i], histograms_of(f.d).probabilities(i), &df, &impossible);
      std::printf("custom (%s), %s: chi2 %.2f, df %d, critical %.2f\n", draw_method_name(m),
                  f.space.names[i].c_str(), chi2, df, chi2_critical_999(df));
      EXPECT_EQ(impossible, 0u) << f.space.names[i] << ": drew an empty bin";
      EXPECT_LT(chi2, chi2_critical_999(df)) << f.space.names[i] << ", " << draw_method_name(m);
    }
    const auto& cs = dynamic_cast<const CustomSampler&>(*sampler);
    EXPECT_EQ(cs.bin_draws(), 3u * kN);
    if (m == DrawMethod::kAlias) {
      EXPECT_EQ(cs.proposals(), cs.bin_draws());
    } else {
      EXPECT_GT(cs.proposals(), cs.bin_draws());
    }
  }
}

TEST(CustomSamplers, CustomJointCellsFitTheJointHistogram) {
  SamplerFixture f;
  constexpr int kN = 100000;
  std::vector<std::uint64_t> support;
  for (const JointCell& c : joint_of(f.d).cells) support.push_back(c.cell);
  const std::vector<double> p = joint_of(f.d).probabilities();
  for (DrawMethod m : {DrawMethod::kAlias, DrawMethod::kRejection}) {
    auto sampler = f.build("custom-joint", m);
    Rng rng(61);
    std::vector<std::uint64_t> counts(support.size() + 1, 0);
    for (int k = 0; k < kN; ++k) {
      const State s = sampler->sample(rng);
      ASSERT_TRUE(f.space.contains(s));
      for (int i = 0; i < 3; ++i) {
        ASSERT_GE(s[i], f.space.lower[i]);
        ASSERT_LE(s[i], f.space.upper[i]);
      }
      State r{};
      const auto rv = normalised(f.space, s);
      std::copy(rv.begin(), rv.end(), r.begin());
      const auto it = std::lower_bound(support.begin(), support.end(), joint_cell_of(r, 3, 5));
      ++counts[it != support.end() && *it == joint_cell_of(r, 3, 5) ? static_cast<std::size_t>(it - support.begin())
                                                                    : support.size()];
    }
    std::vector<double> pp = p;
    pp.push_back(0.0);
    int df;
    std::uint64_t impossible;
    const double chi2 = chi_square(counts, pp, &df, &impossible);
    std::printf("custom-joint (%s), %zu of 125 cells: chi2 %.2f, df %d, critical %.2f\n", draw_method_name(m),
                support.size(), chi2, df, chi2_critical_999(df));
    EXPECT_EQ(impossible, 0u) << "drew an empty cell";
    EXPECT_LT(chi2, chi2_critical_999(df)) << draw_method_name(m);
  }
}

TEST(CustomSamplers, SixDimensionalJointStaysInBounds) {
  const StateSpace space = bicycle_space();
  // 134 samples as in task 5, 10 bins a dimension: 10^6 cells.
  const Distribution d = make_distribution("t5", 1, space, path_like_samples(space, 2, 67, 71), 10, 10);
  EXPECT_EQ(d.m(), 134u);
  for (DrawMethod m : {DrawMethod::kAlias, DrawMethod::kRejection}) {
    CustomJointSampler sampler(space, d, m, 0.0);
    Rng rng(72);
    std::set<std::uint64_t> nonempty;
    for (const JointCell& c : joint_of(d).cells) nonempty.insert(c.cell);
    const int n = m == DrawMethod::kAlias ? 100000 : 500;  // rejection: ~5 10^4 proposals a draw
    for (int k = 0; k < n; ++k) {
      const State s = sampler.sample(rng);
      State r{};
      for (int i = 0; i < 6; ++i) {
        ASSERT_GE(s[i], space.lower[i]);
        ASSERT_LE(s[i], space.upper[i]);
        r[i] = (s[i] - space.lower[i]) / (space.upper[i] - space.lower[i]);
      }
      ASSERT_TRUE(nonempty.count(joint_cell_of(r, 6, 10))) << "an empty cell";
    }
    if (m == DrawMethod::kRejection)
      std::printf("6-D, %zu of 10^6 cells: rejection acceptance %.3g (expected %.3g)\n", joint_of(d).cells.size(),
                  static_cast<double>(sampler.cell_draws()) / static_cast<double>(sampler.proposals()),
                  sampler.joint().acceptance_probability());
  }
}

TEST(CustomSamplers, UniformMixOneIsUniform) {
  SamplerFixture f;
  constexpr int kN = 100000;
  for (const char* name : {"custom", "custom-joint"}) {
    auto sampler = f.build(name, DrawMethod::kAlias, 1.0);
    Rng rng(81);
    std::vector<std::vector<std::uint64_t>> counts(3, std::vector<std::uint64_t>(10, 0));
    for (int k = 0; k < kN; ++k) {
      const State s = sampler->sample(rng);
      for (int i = 0; i < 3; ++i) ++counts[i][bin_of(normalised(f.space, s)[i], 10)];
    }
    for (int i = 0; i < 3; ++i) {
      int df;
      std::uint64_t impossible;
      const double chi2 = chi_square(counts[i], std::vector<double>(10, 0.1), &df, &impossible);
      EXPECT_LT(chi2, chi2_critical_999(df)) << name << ", " << f.space.names[i];
    }
  }
}

TEST(CustomSamplers, UniformMixFraction) {
  SamplerFixture f;
  constexpr int kN = 100000;
  auto sampler = f.build("custom", DrawMethod::kAlias, 0.3);
  Rng rng(82);
  for (int k = 0; k < kN; ++k) sampler->sample(rng);
  const double frac = static_cast<double>(dynamic_cast<const CustomSampler&>(*sampler).uniform_draws()) / kN;
  EXPECT_NEAR(frac, 0.3, 5 * std::sqrt(0.3 * 0.7 / kN));
}

TEST(CustomSamplers, UniformMixZeroIsThePapersStream) {
  // The reference: the samplers' documented order of draws, written out by hand.
  SamplerFixture f;
  for (DrawMethod m : {DrawMethod::kAlias, DrawMethod::kRejection}) {
    std::array<DiscreteDraw, 3> marg;
    for (int i = 0; i < 3; ++i) marg[i] = DiscreteDraw::from_dense(histograms_of(f.d).counts[i], m);
    std::vector<DiscreteDraw::Entry> entries;
    for (const JointCell& c : joint_of(f.d).cells) entries.push_back({c.cell, c.count});
    DiscreteDraw joint = DiscreteDraw::from_sparse(125, entries, m);
    auto custom = f.build("custom", m, 0.0);
    auto custom_joint = f.build("custom-joint", m, 0.0);
    Rng a(91), ref(91), b(92), ref_b(92);
    for (int k = 0; k < 2000; ++k) {
      State want{};
      for (int i = 0; i < 3; ++i) {
        const double bin = static_cast<double>(marg[i].draw(ref));
        const double r = (bin + ref.uniform01()) / 10.0;
        want[i] = std::clamp(f.space.lower[i] + r * (f.space.upper[i] - f.space.lower[i]), f.space.lower[i],
                             f.space.upper[i]);
      }
      ASSERT_EQ(custom->sample(a), want) << k;
      int bins[kMaxStateDim];
      decode_joint_cell(joint.draw(ref_b), 3, 5, bins);
      for (int i = 0; i < 3; ++i) {
        const double r = (bins[i] + ref_b.uniform01()) / 5.0;
        want[i] = std::clamp(f.space.lower[i] + r * (f.space.upper[i] - f.space.lower[i]), f.space.lower[i],
                             f.space.upper[i]);
      }
      ASSERT_EQ(custom_joint->sample(b), want) << k;
    }
  }
  // The check is sensitive: any mixture > 0 consumes a draw and changes the stream.
  auto plain = f.build("custom", DrawMethod::kAlias, 0.0);
  auto tiny = f.build("custom", DrawMethod::kAlias, 1e-300);
  Rng r1(5), r2(5);
  EXPECT_NE(plain->sample(r1), tiny->sample(r2));
}

TEST(CustomSamplers, FactoriesCheckTheirInputs) {
  SamplerFixture f;
  const SamplerInputs none{&f.space, State{}, 0.05, nullptr, Json::object()};
  try {
    sampler_spec("custom").make(none);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "sampler custom needs a distribution (--distribution FILE)");
  }
  try {
    sampler_spec("custom-joint").make(none);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "sampler custom-joint needs a distribution (--distribution FILE)");
  }
  for (const char* name : {"custom", "custom-joint"}) {
    for (double mix : {-0.1, 1.5, std::nan("")})
      EXPECT_THROW(f.build(name, DrawMethod::kAlias, mix), std::invalid_argument) << name << " mix " << mix;
    StateSpace other = f.space;
    other.upper[1] = 2.0;
    SamplerInputs c{&other, State{}, 0.05, &f.d, Json::object()};
    EXPECT_THROW(sampler_spec(name).make(c), std::invalid_argument) << name << ": other bounds";
    const StateSpace six = bicycle_space();
    c.space = &six;
    EXPECT_THROW(sampler_spec(name).make(c), std::invalid_argument) << name << ": other dimension";
    // Parameters are the spec's own: an undeclared one, a wrong type or an unknown draw method.
    c.space = &f.space;
    for (const Json& bad : {Json{{"bins", 3}}, Json{{"draw", 1}}, Json{{"draw", "Alias"}}, Json{{"uniform_mix", "0.5"}}}) {
      c.params = bad;
      EXPECT_THROW(sampler_spec(name).make(c), std::invalid_argument) << name << ": " << bad.dump();
    }
  }
  // The samplers that need no distribution refuse one, and take no parameters.
  for (const char* name : {"uniform", "goal-bias"}) {
    EXPECT_FALSE(sampler_spec(name).needs_distribution);
    EXPECT_THROW(sampler_spec(name).make({&f.space, State{}, 0.05, &f.d, Json::object()}), std::invalid_argument) << name;
    EXPECT_THROW(sampler_spec(name).make({&f.space, State{}, 0.05, nullptr, Json{{"draw", "alias"}}}), std::invalid_argument)
        << name;
  }
  EXPECT_TRUE(sampler_spec("custom").needs_distribution);
  EXPECT_TRUE(sampler_spec("custom-joint").needs_distribution);
  EXPECT_EQ(sampler_spec("custom").resolve_params(Json::object()), (Json{{"draw", "alias"}, {"uniform_mix", 0.0}}));
}

TEST(CustomSamplers, DrawingDoesNotAllocate) {
  SamplerFixture f;
  for (const char* name : {"custom", "custom-joint"})
    for (DrawMethod m : {DrawMethod::kAlias, DrawMethod::kRejection})
      for (double mix : {0.0, 0.5}) {
        auto sampler = f.build(name, m, mix);
        Rng rng(7);
        const long before = testing::allocation_count();
        State sum{};
        for (int k = 0; k < 10000; ++k) sum[0] += sampler->sample(rng)[0];
        EXPECT_EQ(testing::allocation_count() - before, 0) << name << ", " << draw_method_name(m) << ", mix " << mix;
        EXPECT_GT(sum[0], 0.0);
      }
}

}  // namespace
}  // namespace rrtbench
