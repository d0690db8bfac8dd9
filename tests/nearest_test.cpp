#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "test_support.h"
#include "core/nearest.h"
#include "core/nearest_kdtree.h"
#include "core/planning/rrt.h"
#include "core/random.h"
#include "core/samplers/uniform_sampler.h"
#include "core/scenario.h"

namespace rrtbench {
namespace {

StateSpace space() { return testing::task1_space(); }

Metric metric(double w1, double w2) {
  return builtin_metrics().at("kinematic").build({{"position_weight", w1}, {"heading_weight", w2}}, space());
}

// Points in clusters (as RRT trees are), some exact duplicates, some on a coarse lattice so
// that many distances tie exactly.
std::vector<State> tree_like_points(int n, Rng& rng) {
  std::vector<State> pts;
  State centre{0.9, 0.5, 0.0};
  for (int i = 0; i < n; ++i) {
    if (i % 50 == 0) centre = {rng.uniform(0, 1.8), rng.uniform(0, 1.125), rng.uniform(-3.1, 3.1)};
    State p;
    switch (i % 4) {
      case 0:  // lattice
        p = {std::round(rng.uniform(0, 1.8) * 8) / 8, std::round(rng.uniform(0, 1.125) * 8) / 8,
             std::round(rng.uniform(-3, 3)) / 2};
        break;
      case 1:  // duplicate of an earlier point
        p = pts.empty() ? centre : pts[static_cast<std::size_t>(rng.uniform(0, static_cast<double>(pts.size())))];
        break;
      default:  // cluster
        p = {std::clamp(centre[0] + rng.uniform(-0.1, 0.1), 0.0, 1.8),
             std::clamp(centre[1] + rng.uniform(-0.1, 0.1), 0.0, 1.125),
             wrap_angle(centre[2] + rng.uniform(-0.5, 0.5))};
    }
    pts.push_back(p);
  }
  return pts;
}

void expect_same_as_scan(const Metric& m, int n, std::uint64_t seed,
                         NearestKdTree::LeafScan leaf_scan = NearestKdTree::LeafScan::kFastest) {
  Rng rng(seed);
  const auto pts = tree_like_points(n, rng);
  NearestKdTree index(m, n, leaf_scan);
  LinearNearest scan(m, n);
  for (const State& p : pts) {
    index.insert(p);
    scan.insert(p);
  }
  for (int k = 0; k < 3000; ++k) {
    State q;
    if (k % 3 == 0) {
      q = pts[static_cast<std::size_t>(rng.uniform(0, n))];  // exact ties with stored points
    } else if (k % 3 == 1) {
      q = {std::round(rng.uniform(0, 1.8) * 8) / 8, std::round(rng.uniform(0, 1.125) * 8) / 8,
           std::round(rng.uniform(-3, 3)) / 2};
    } else {  // anywhere, including outside the bounds and at theta = pi
      q = {rng.uniform(-0.5, 2.3), rng.uniform(-0.5, 1.6), k % 7 == 0 ? std::numbers::pi : rng.uniform(-3.2, 3.2)};
    }
    ASSERT_EQ(index.nearest(q), scan.nearest(q)) << "query " << k << " n=" << n;
  }
}

TEST(NearestKdTree, MatchesLinearScanIncludingTies) {
  for (int n : {1, 2, 17, 33, 500, 5000}) {
    expect_same_as_scan(metric(0.8, 0.2), n, 100 + n);
    expect_same_as_scan(metric(0.8, 0.2), n, 100 + n, NearestKdTree::LeafScan::kPortable);
  }
  expect_same_as_scan(metric(0.9, 0.1), 3000, 7);
}

// A metric laid out as the kinematic one but whose third coordinate is not an angle: the
// layout scans must not take it for one.
TEST(NearestKdTree, MatchesLinearScanWhenTheThirdCoordinateIsNoAngle) {
  Metric m = metric(0.8, 0.2);
  m.is_angle[2] = false;
  for (const auto leaf_scan : {NearestKdTree::LeafScan::kFastest, NearestKdTree::LeafScan::kPortable})
    for (int n : {33, 2000}) expect_same_as_scan(m, n, 300 + n, leaf_scan);
}

// Under the six-coordinate dynamic metric: points on a coarse lattice and duplicates, so that
// many weighted sums tie exactly, queried by stored points, lattice points and anything.
TEST(NearestKdTree, MatchesLinearScanIncludingTiesUnderTheDynamicMetric) {
  const Metric m = testing::dynamic_metric(0.5, 0.25, 0.125, 0.25, 0.5);
  const auto lattice = [](Rng& rng) {
    State p{};
    for (int i = 0; i < 6; ++i) p[i] = std::round(rng.uniform(-3, 3) * 2) / 4;
    return p;
  };
  for (const auto leaf_scan : {NearestKdTree::LeafScan::kFastest, NearestKdTree::LeafScan::kPortable}) {
    Rng rng(77);
    constexpr int kN = 3000;
    NearestKdTree index(m, kN, leaf_scan);
    LinearNearest scan(m, kN);
    std::vector<State> pts;
    for (int i = 0; i < kN; ++i) {
      pts.push_back(i % 4 == 1 ? pts[static_cast<std::size_t>(rng.uniform(0, static_cast<double>(pts.size())))]
                               : lattice(rng));
      index.insert(pts.back());
      scan.insert(pts.back());
    }
    for (int k = 0; k < 3000; ++k) {
      State q = k % 3 == 0 ? pts[static_cast<std::size_t>(rng.uniform(0, kN))] : lattice(rng);
      if (k % 3 == 2)
        for (int i = 0; i < 6; ++i) q[i] = rng.uniform(-1.6, 1.6);
      ASSERT_EQ(index.nearest(q), scan.nearest(q)) << "query " << k;
    }
  }
}

TEST(NearestKdTree, MatchesLinearScanWhenATermHasNoWeight) {
  expect_same_as_scan(metric(1.0, 0.0), 2000, 8);
  expect_same_as_scan(metric(0.0, 1.0), 2000, 9);
  expect_same_as_scan(metric(0.0, 0.0), 300, 10);  // all distances tie: the first vertex wins
}

// A leaf scanned with no best yet is first estimated without square roots (within 2^-13 of
// each value, relative): vertices in one leaf, all at values that differ by less than that,
// still give the linear scan's answer. Values of every size from 1e-5 up, split between the
// position and the heading term in every proportion, leaves not a whole number of eights, and
// exact copies of earlier vertices (the first must win).
TEST(NearestKdTree, MatchesLinearScanWhenDistancesDifferBelowTheEstimatesError) {
  const Metric m = metric(0.8, 0.2);
  const double factor = m.position_factor(), w = m.term_weight[2];
  for (const auto leaf_scan : {NearestKdTree::LeafScan::kFastest, NearestKdTree::LeafScan::kPortable}) {
    Rng rng(19);
    for (int round = 0; round < 600; ++round) {
      const State q{rng.uniform(0.6, 1.2), rng.uniform(0.4, 0.7), rng.uniform(-3.0, 3.0)};
      const double value = factor * 0.3 * std::pow(10.0, rng.uniform(-4.0, 0.5));
      const int n = NearestKdTree::bucket_for(3) - round % 11;
      NearestKdTree index(m, n, leaf_scan);
      LinearNearest scan(m, n);
      std::vector<State> inserted;
      for (int k = 0; k < n; ++k) {
        State p;
        if (k > 0 && k % 37 == 0) {
          p = inserted[static_cast<std::size_t>(rng.uniform(0.0, static_cast<double>(k)))];
        } else {
          const double target = value * (1.0 + rng.uniform(0.0, 1e-5));
          const double heading_part = round % 3 == 0 ? 0.0 : rng.uniform(0.0, std::min(target, w * 3.0));
          const double radius = (target - heading_part) / factor, angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
          p = {q[0] + radius * std::cos(angle), q[1] + radius * std::sin(angle),
               wrap_angle(q[2] + (rng.uniform(0.0, 1.0) < 0.5 ? 1.0 : -1.0) * heading_part / w)};
        }
        inserted.push_back(p);
        index.insert(p);
        scan.insert(p);
      }
      ASSERT_EQ(index.nearest(q), scan.nearest(q)) << "round " << round;
    }
  }
}

// Values near the largest double, in a leaf that is not a whole number of eights: the least
// estimate times the slack rounds to inf, and the unused slots past the leaf's count (zeros
// here) must still not be taken.
TEST(NearestKdTree, EstimatesNearTheLargestDoubleKeepToTheLeafsSlots) {
  Metric m = metric(1.0, 1.0);
  m.position_weight = 8e307 * m.position_scale;  // factor 8e307
  m.term_weight[2] = 1e-300;
  ASSERT_DOUBLE_EQ(m.position_factor(), 8e307);
  for (const auto leaf_scan : {NearestKdTree::LeafScan::kFastest, NearestKdTree::LeafScan::kPortable}) {
    NearestKdTree index(m, 8, leaf_scan);
    LinearNearest scan(m, 8);
    const State q{2.0, 0.5, 0.0};
    // Vertex 3 is 2.2457 from q: its value, 1.7966e308, is within 2^-10 of the largest double.
    // The others are 2.4 away, and their values overflow to inf. The slots past the count hold
    // zeros, 2.06 from q.
    for (int k = 0; k < 5; ++k) {
      const State p{q[0] + (k == 3 ? 2.2457 : 2.4), q[1], 0.0};
      index.insert(p);
      scan.insert(p);
    }
    ASSERT_EQ(scan.nearest(q), 3);
    EXPECT_EQ(index.nearest(q), 3);
  }
}

TEST(NearestKdTree, EarliestOfEqualVerticesWins) {
  const Metric m = metric(0.8, 0.2);
  NearestKdTree index(m, 10);
  index.insert({1.0, 1.0, 0.0});
  index.insert({0.5, 0.5, 1.0});
  index.insert({0.5, 0.5, 1.0});
  EXPECT_EQ(index.nearest({0.5, 0.5, 1.0}), 1);
  index.clear();
  index.insert({0.5, 0.5, 1.0});
  EXPECT_EQ(index.nearest({1.7, 1.1, -3.0}), 0);
}

TEST(NearestKdTree, ManyCoincidentStatesStillSplitAndTieToTheFirst) {
  const Metric m = metric(0.8, 0.2);
  constexpr int kN = 1000;
  NearestKdTree index(m, kN + 1);
  index.insert({0.2, 0.2, 0.0});
  for (int i = 0; i < kN; ++i) index.insert({0.9, 0.6, 2.0});  // buckets of equal states
  EXPECT_EQ(index.nearest({0.9, 0.6, 2.0}), 1);
  EXPECT_EQ(index.nearest({0.95, 0.7, 1.0}), 1);
  EXPECT_EQ(index.nearest({0.1, 0.1, 0.1}), 0);
  EXPECT_EQ(index.size(), kN + 1);
}

// A vertex with a NaN or infinite coordinate the metric weighs is never the nearest of a finite
// query; one whose only non-finite coordinate has no weight (the heading, under the second
// metric) is an ordinary vertex, and so is a query's NaN there. All as the linear scan has it,
// in trees of every mix. Vertex 0 stays finite: the scan (MSL's) starts from it whatever its
// value, and for a planner it is the start state, which is always finite.
TEST(NearestKdTree, NonFiniteVerticesAreAsTheScanHasThem) {
  for (const Metric& m : {metric(0.8, 0.2), metric(1.0, 0.0)}) {
    for (int nan_every : {1, 2, 3}) {
      Rng rng(40 + nan_every);
      constexpr int kN = 600;
      NearestKdTree index(m, kN);
      LinearNearest scan(m, kN);
      for (int i = 0; i < kN; ++i) {
        State p{rng.uniform(0, 1.8), rng.uniform(0, 1.125), rng.uniform(-3.1, 3.1)};
        if (i % nan_every == 0 && i % 5 != 0) p[i % 3] = i % 2 ? std::numeric_limits<double>::quiet_NaN() : INFINITY;
        index.insert(p);
        scan.insert(p);
      }
      for (int k = 0; k < 500; ++k) {
        State q{rng.uniform(0, 1.8), rng.uniform(0, 1.125), rng.uniform(-3.1, 3.1)};
        if (m.term_weight[2] == 0.0 && k % 2 == 0) q[2] = std::numeric_limits<double>::quiet_NaN();
        ASSERT_EQ(index.nearest(q), scan.nearest(q))
            << "query " << k << ", every " << nan_every << ", heading weight " << m.term_weight[2];
      }
    }
  }
}

TEST(NearestKdTree, AngleWrapsAcrossPi) {
  // Headings just either side of +-pi are close: the bound must go the short way round. Three
  // leaves' worth of headings from -3.0 to 2.67, so that leaves' boxes are pruned by heading.
  const Metric m = metric(0.0, 1.0);
  const int n = 3 * NearestKdTree::bucket_for(3);
  NearestKdTree index(m, n + 1);
  for (int i = 0; i < n; ++i) index.insert({0.5, 0.5, -3.0 + i * (5.67 / n)});
  index.insert({0.5, 0.5, -3.14});
  EXPECT_EQ(index.nearest({0.5, 0.5, 3.14}), n);
}

TEST(NearestKdTree, NonFiniteQueryIsAnErrorNotVertexMinusOne) {
  // A NaN or infinite query makes every distance non-finite; the index must not answer -1,
  // which the planner would use as a vertex id.
  const Metric m = metric(0.8, 0.2);
  const int n = 2 * NearestKdTree::bucket_for(3) + 2;  // more than one leaf
  NearestKdTree index(m, n);
  for (int i = 0; i < n; ++i) index.insert({0.01 * i, 0.005 * i, 0.0});
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(index.nearest({nan, 0.5, 0.0}), std::domain_error);
  EXPECT_THROW(index.nearest({inf, 0.5, 0.0}), std::domain_error);
  EXPECT_EQ(index.nearest({0.0, 0.0, 0.0}), 0);
}

// The trees the planner grows (clustered along its frontier, many vertices a single step apart),
// queried by the planner's own U-PDF, by vertices themselves (exact ties), and by states with
// unwrapped angles (the path that cannot use the leaf columns): under task 1's kinematic metric
// and task 5's 6-D dynamic metric.
void expect_planner_tree_matches_scan(const std::string& scenario_file, int max_iterations,
                                      NearestKdTree::LeafScan leaf_scan) {
  Scenario sc = testing::load_or_die(scenario_file);
  for (int i = 0; i < sc.space.dim; ++i) sc.planner.goal_tolerance[i] = 1e-9;  // never succeeds
  sc.planner.max_iterations = max_iterations;
  const ScenarioSetup setup = build_setup(sc);
  const Problem p = setup.problem(sc);
  Rrt rrt(p);
  UniformSampler sampler(sc.space);
  Rng rng(3);
  (void)rrt.plan(p.start, sampler, rng);
  const std::vector<State>& vertices = rrt.tree().state;
  ASSERT_GT(vertices.size(), 300u) << scenario_file;
  NearestKdTree index(setup.metric, static_cast<int>(vertices.size()), leaf_scan);
  LinearNearest scan(setup.metric, static_cast<int>(vertices.size()));
  Rng q(4);
  for (std::size_t n = 0; n < vertices.size(); ++n) {
    index.insert(vertices[n]);
    scan.insert(vertices[n]);
    if (n % 97 != 0) continue;  // query the tree as it grows
    for (int k = 0; k < 40; ++k) {
      State x = k % 4 == 0 ? vertices[static_cast<std::size_t>(q.uniform(0, static_cast<double>(n + 1)))]
                           : sampler.sample(q);
      if (k % 4 == 1)
        for (int i = 0; i < sc.space.dim; ++i)
          if (sc.space.is_angle[i]) x[i] += (k % 8 == 1 ? 2.0 : -4.0) * std::numbers::pi;
      ASSERT_EQ(index.nearest(x), scan.nearest(x)) << scenario_file << " after " << n + 1 << " vertices, query " << k;
    }
  }
}

TEST(NearestKdTree, MatchesLinearScanOnPlannerGrownTreesUnderEveryMetric) {
  for (const auto leaf_scan : {NearestKdTree::LeafScan::kFastest, NearestKdTree::LeafScan::kPortable}) {
    expect_planner_tree_matches_scan("scenarios/task1.json", 6000, leaf_scan);   // kinematic, 3-D
    expect_planner_tree_matches_scan("scenarios/task5.json", 10000, leaf_scan);  // dynamic, 6-D
  }
}

}  // namespace
}  // namespace rrtbench
