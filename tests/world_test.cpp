#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "core/random.h"
#include "core/scenario.h"
#include "core/world.h"
#include "test_support.h"

namespace rrtbench {
namespace {

constexpr double kFront = 0.39 - 0.0675;  // reference point to the front edge
constexpr double kRear = 0.0675;
constexpr double kHalfWidth = 0.0975;

World world_with(std::vector<std::vector<Vec2>> polygons) {
  std::vector<Obstacle> obstacles;
  for (auto& p : polygons) obstacles.push_back({std::move(p)});
  return World(Rect{0, 0, 3, 2}, std::move(obstacles), FootprintDef{});
}

std::vector<Vec2> box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

TEST(World, FreePoseFarFromEverything) {
  const World w = world_with({box(1.0, 0.5, 1.2, 0.9)});
  EXPECT_TRUE(w.footprint_free(0.4, 1.5, 0.3));
}

TEST(World, TouchingAnObstacleIsACollision) {
  const World w = world_with({box(1.0, 0.5, 1.2, 0.9)});
  EXPECT_FALSE(w.footprint_free(1.0 - kFront, 0.7, 0.0));  // front edge on the obstacle's face
  EXPECT_FALSE(w.footprint_free(1.0 - kFront + 0.01, 0.7, 0.0));  // 1 cm inside
}

TEST(World, OneMillimetreGapIsFree) {
  // With Box2D's default 1 cm polygon skin this would be a collision.
  const World w = world_with({box(1.0, 0.5, 1.2, 0.9)});
  EXPECT_TRUE(w.footprint_free(1.0 - kFront - 0.001, 0.7, 0.0));
  EXPECT_TRUE(w.footprint_free(0.6, 0.5 - kHalfWidth - 0.001, 0.0));  // 1 mm below the obstacle
  EXPECT_FALSE(w.footprint_free(0.8, 0.5 - kHalfWidth + 0.001, 0.0));  // 1 mm overlap from below
}

TEST(World, RotatedObstacle) {
  // A square turned 45 degrees: a diamond with its left tip at (0.9, 0.5).
  const World w = world_with({{{1.1, 0.5}, {1.0, 0.6}, {0.9, 0.5}, {1.0, 0.4}}});
  EXPECT_TRUE(w.footprint_free(0.89 - kFront, 0.5, 0.0));
  EXPECT_FALSE(w.footprint_free(0.91 - kFront, 0.5, 0.0));
  // Front edge at x = 0.95 alongside the upper flank, where the diamond reaches y = 0.55: the
  // bounding boxes overlap (car from y = 0.58, diamond up to 0.6) but the shapes do not.
  EXPECT_TRUE(w.footprint_free(0.95 - kFront, 0.58 + kHalfWidth, 0.0));
  EXPECT_FALSE(w.footprint_free(0.95 - kFront, 0.54 + kHalfWidth, 0.0));
}

TEST(World, RotatedFootprint) {
  const World w = world_with({box(1.0, 0.5, 1.2, 0.9)});
  // Facing up (+y) just below the obstacle: the front edge is at y + kFront.
  EXPECT_TRUE(w.footprint_free(1.1, 0.5 - kFront - 0.002, std::numbers::pi / 2));
  EXPECT_FALSE(w.footprint_free(1.1, 0.5 - kFront + 0.002, std::numbers::pi / 2));
  // The same place facing right does not reach the obstacle at all.
  EXPECT_TRUE(w.footprint_free(1.1 - 0.5, 0.5 - kFront + 0.002, 0.0));
}

TEST(World, FootprintMustStayInsideTheBounds) {
  const World w = world_with({});
  EXPECT_TRUE(w.footprint_free(kRear + 0.001, 1.0, 0.0));
  EXPECT_FALSE(w.footprint_free(kRear - 0.001, 1.0, 0.0));     // rear edge past x = 0
  EXPECT_FALSE(w.footprint_free(3.0 - kFront + 0.001, 1.0, 0.0));  // front edge past x = 3
  EXPECT_FALSE(w.footprint_free(1.0, kHalfWidth - 0.001, 0.0));  // side past y = 0
  EXPECT_FALSE(w.footprint_free(1.0, 2.0 - kFront + 0.001, std::numbers::pi / 2));
  EXPECT_TRUE(w.footprint_free(1.0, 2.0 - kFront - 0.001, std::numbers::pi / 2));
  // A diagonal pose whose reference point is well inside but whose corner is not.
  EXPECT_FALSE(w.footprint_free(0.1, 0.1, std::numbers::pi / 4));
}

TEST(World, RejectsDegeneratePolygonsBeforeBox2DSeesThem) {
  EXPECT_THROW(world_with({{{0, 0}, {1, 0}, {2, 0}}}), std::invalid_argument);
  EXPECT_THROW(world_with({{{0, 0}, {1, 0}, {1, 1}, {0.5, 0.2}, {0, 1}}}), std::invalid_argument);
}

// Oracle: separating-axis test in double precision for two convex polygons.
double separation(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double best = -INFINITY;
  for (const auto* p : {&a, &b}) {
    const auto& poly = *p;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 e{poly[(i + 1) % poly.size()].x - poly[i].x, poly[(i + 1) % poly.size()].y - poly[i].y};
      const double len = std::hypot(e.x, e.y);
      const Vec2 n{-e.y / len, e.x / len};
      double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
      for (const Vec2& v : a) {
        amin = std::min(amin, n.x * v.x + n.y * v.y);
        amax = std::max(amax, n.x * v.x + n.y * v.y);
      }
      for (const Vec2& v : b) {
        bmin = std::min(bmin, n.x * v.x + n.y * v.y);
        bmax = std::max(bmax, n.x * v.x + n.y * v.y);
      }
      best = std::max(best, std::max(bmin - amax, amin - bmax));
    }
  }
  return best;  // > 0: separated by that much along some axis
}

TEST(World, AgreesWithASeparatingAxisOracleOnRandomPoses) {
  const std::vector<std::vector<Vec2>> polys = {
      box(1.0, 0.5, 1.2, 0.9), {{2.0, 1.0}, {2.4, 1.2}, {2.2, 1.6}, {1.9, 1.4}}, {{0.5, 1.5}, {0.8, 1.4}, {0.7, 1.8}}};
  const World w = world_with(polys);
  Rng rng(11);
  int hits = 0, compared = 0;
  for (int k = 0; k < 20000; ++k) {
    const double x = rng.uniform(0.4, 2.6), y = rng.uniform(0.4, 1.6), th = rng.uniform(-3.14, 3.14);
    const auto corners = w.footprint_corners(x, y, th);
    bool inside = true;
    for (const Vec2& c : corners) inside = inside && c.x >= 0 && c.x <= 3 && c.y >= 0 && c.y <= 2;
    double margin = INFINITY;
    bool overlap = false;
    for (const auto& p : polys) {
      const double s = separation(corners, p);
      margin = std::min(margin, std::fabs(s));
      overlap = overlap || s <= 0.0;
    }
    if (margin < 1e-5) continue;  // too close to call in Box2D's single precision
    ++compared;
    hits += overlap;
    EXPECT_EQ(w.footprint_free(x, y, th), inside && !overlap) << x << " " << y << " " << th;
  }
  EXPECT_GT(compared, 19000);
  EXPECT_GT(hits, 1000);  // the sample exercises the overlap branch, not only free space
}

// ---------------------------------------------------------------------------------------------
// Oracle: footprint_free (exact double-precision pre-test, Box2D only when too close to call)
// must give footprint_free_box2d's answer (the bounding-circle reject and b2TestOverlap alone)
// on every pose, bit for bit, because planners' trees are hashed by the regression tests.
// These tests fail when the margin is broken: with margin 0 thousands of poses per world
// disagree, with 1.2e-6 m (Box2D's own threshold) tens do, and a fixed 1e-4 m margin fails the
// 1 km world; so does certifying overlap short of -margin.
// ---------------------------------------------------------------------------------------------

// Compares the two paths on every pose it is given, and measures, with the double-precision SAT
// oracle above, how far from contact Box2D's float answer ever departs from the exact one: the
// pre-test's margin must stay far above that.
struct Oracle {
  explicit Oracle(const World& w) : world(w) {
    for (const Obstacle& o : w.obstacles()) polys.push_back(o.polygon);
  }

  void check(double x, double y, double th) {
    ++poses;
    const bool fast = world.footprint_free(x, y, th), box2d = world.footprint_free_box2d(x, y, th);
    if (fast != box2d && ++mismatches <= 10)
      ADD_FAILURE() << "footprint_free " << fast << ", Box2D " << box2d << " at pose "
                    << std::hexfloat << x << " " << y << " " << th << std::defaultfloat << " ("
                    << x << " " << y << " " << th << ")";
    free += box2d;
    // The same answer from a rotation a model composed (KinematicCar::propagate_all_rotations):
    // its cos and sin off by up to 1e-12.
    const HeadingRotation r{std::cos(th) + perturb.uniform(-1e-12, 1e-12),
                            std::sin(th) + perturb.uniform(-1e-12, 1e-12)};
    if (world.footprint_free(x, y, th, r) != box2d && ++rotation_mismatches <= 10)
      ADD_FAILURE() << "footprint_free with a composed rotation differs from Box2D's " << box2d << " at pose "
                    << std::hexfloat << x << " " << y << " " << th << std::defaultfloat;
    // Box2D turns the footprint by float(th): beyond |th| = 16 that is no longer th to 1e-5 m,
    // and footprint_free leaves such poses to Box2D altogether.
    if (!std::isfinite(x) || !std::isfinite(y) || !(std::fabs(th) <= 16.0)) return;
    const auto corners = world.footprint_corners(x, y, th);
    const Rect& b = world.bounds();
    for (const Vec2& c : corners)  // near or past the bounds: the (unchanged) bounds test decides
      if (!(c.x > b.min_x + 1e-9 && c.x < b.max_x - 1e-9 && c.y > b.min_y + 1e-9 && c.y < b.max_y - 1e-9))
        return;
    double closest = INFINITY;
    bool overlap = false;
    for (const auto& p : polys) {
      const double s = separation(corners, p);
      closest = std::min(closest, std::fabs(s));
      overlap = overlap || s <= 0.0;
    }
    near += closest < 1e-4;  // within the pre-test's margin on the task worlds: Box2D decides
    if (box2d == overlap) {   // Box2D's float answer is not the exact one
      ++box2d_inexact;
      worst_box2d = std::max(worst_box2d, closest);
    }
  }

  const World& world;
  std::vector<std::vector<Vec2>> polys;
  Rng perturb{12345};
  long poses = 0, mismatches = 0, rotation_mismatches = 0, free = 0, near = 0, box2d_inexact = 0;
  double worst_box2d = 0.0;  // largest |SAT gap| at which Box2D's answer differed from exact
};

// Signed distances to contact for the adversarial poses: positive apart, negative inside,
// around 1 mm, the 1e-4 m margin, Box2D's 1.2e-6 m threshold, and float rounding.
constexpr double kOffsets[] = {1e-3, 1.02e-4, 1e-4, 0.98e-4, 1e-5, 2e-6, 1.3e-6, 1.2e-6,
                               1.1e-6, 1e-6, 5e-7, 1e-7, 1e-8, 0.0};
constexpr double kTilts[] = {0.0, 1e-9, -1e-9, 1e-7, -1e-7, 1e-5, -1e-5, 1e-3, -1e-3};

Vec2 unit(double x, double y) {
  const double l = std::hypot(x, y);
  return {x / l, y / l};
}

// Outward unit normal of edge i -> i+1 of a convex polygon of either winding.
Vec2 outward_normal(const std::vector<Vec2>& p, std::size_t i) {
  double area2 = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k)
    area2 += p[k].x * p[(k + 1) % p.size()].y - p[k].y * p[(k + 1) % p.size()].x;
  const Vec2 &a = p[i], &b = p[(i + 1) % p.size()];
  const double turn = area2 > 0 ? 1.0 : -1.0;
  return unit(turn * (b.y - a.y), -turn * (b.x - a.x));
}

// The footprint's corners relative to the reference point at heading th.
std::vector<Vec2> corner_offsets(const World& w, double th) { return w.footprint_corners(0, 0, th); }

// Poses whose footprint's lowest corner along an edge's outward normal n sits at signed
// distance d from a random point of that edge: the footprint lies in n.z >= n.q + d. With
// `aligned`, a footprint side is parallel to the edge up to a tilt (edge on edge).
void edge_contacts(Oracle& o, Rng& rng, bool aligned, int samples) {
  for (const auto& poly : o.polys)
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 n = outward_normal(poly, i), a = poly[i], b = poly[(i + 1) % poly.size()];
      for (double d0 : kOffsets)
        for (double d : {d0, -d0})
          for (int k = 0; k < samples; ++k) {
            double th = rng.uniform(-std::numbers::pi, std::numbers::pi);
            if (aligned) {
              const int side = static_cast<int>(rng.uniform(0, 4));
              const double tilt = kTilts[static_cast<int>(rng.uniform(0, std::size(kTilts)))];
              th = std::atan2(-n.y, -n.x) - side * std::numbers::pi / 2 + tilt;
            }
            const auto c = corner_offsets(o.world, th);
            const Vec2 low = *std::min_element(c.begin(), c.end(), [&](const Vec2& p, const Vec2& q) {
              return n.x * p.x + n.y * p.y < n.x * q.x + n.y * q.y;
            });
            const double t = k % 7 == 0 ? (k % 2) : rng.uniform(0, 1);  // edge ends included
            const Vec2 q{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
            o.check(q.x + d * n.x - low.x, q.y + d * n.y - low.y, th);
          }
    }
}

// Poses touching an obstacle vertex p along a direction `dir` of its normal cone (so the
// obstacle lies in dir.z <= dir.p), at signed distance d: a footprint corner at p + d dir with
// the footprint turned away from the obstacle, or a footprint side facing -dir through
// p + d dir (ends of the side included: corner on corner).
void vertex_contacts(Oracle& o, Rng& rng, int samples) {
  const double hl = o.world.footprint().length_m / 2, hw = o.world.footprint().width_m / 2;
  for (const auto& poly : o.polys)
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 n1 = outward_normal(poly, (i + poly.size() - 1) % poly.size());
      const Vec2 n2 = outward_normal(poly, i), p = poly[i];
      for (double d0 : kOffsets)
        for (double d : {d0, -d0})
          for (int k = 0; k < samples; ++k) {
            const double l = k % 5 == 0 ? (k % 2) : rng.uniform(0, 1);  // the cone's sides too
            const Vec2 dir = unit(n1.x * (1 - l) + n2.x * l, n1.y * (1 - l) + n2.y * l);
            const int j = static_cast<int>(rng.uniform(0, 4));
            double th;
            Vec2 f;  // the footprint point placed at p + d dir, relative to the reference point
            if (k % 2 == 0) {  // corner j: its direction from the centre points along -dir
              const double sx = (j == 1 || j == 2) ? hl : -hl, sy = j >= 2 ? hw : -hw;
              th = std::atan2(-dir.y, -dir.x) - std::atan2(sy, sx) + rng.uniform(-0.2, 0.2);
              f = corner_offsets(o.world, th)[static_cast<std::size_t>(j)];
            } else {  // side j -> j+1 (rear right, front right, front left, rear left)
              th = std::atan2(-dir.y, -dir.x) - (j - 1) * std::numbers::pi / 2 +
                   kTilts[static_cast<int>(rng.uniform(0, std::size(kTilts)))];
              const auto c = corner_offsets(o.world, th);
              const Vec2 c0 = c[static_cast<std::size_t>(j)], c1 = c[static_cast<std::size_t>((j + 1) % 4)];
              const double t = k % 3 == 0 ? (k % 2) : rng.uniform(0, 1);
              f = {c0.x + t * (c1.x - c0.x), c0.y + t * (c1.y - c0.y)};
            }
            o.check(p.x + d * dir.x - f.x, p.y + d * dir.y - f.y, th);
          }
    }
}

// Uniform poses over the whole world, then around each obstacle (its box grown by the reach).
void random_poses(Oracle& o, Rng& rng, int count) {
  const Rect& b = o.world.bounds();
  for (int k = 0; k < count; ++k)
    o.check(rng.uniform(b.min_x, b.max_x), rng.uniform(b.min_y, b.max_y),
            rng.uniform(-std::numbers::pi, std::numbers::pi));
  for (const auto& poly : o.polys) {  // (no obstacles: no loop, no division)
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (const Vec2& p : poly) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    for (int k = 0; k < count / static_cast<int>(o.polys.size()); ++k)
      o.check(rng.uniform(x0 - 0.4, x1 + 0.4), rng.uniform(y0 - 0.4, y1 + 0.4), rng.uniform(-4.0, 4.0));
  }
}

// Poses whose footprint's bounding box is at signed distance d from a wall (inside for d > 0).
void wall_contacts(Oracle& o, Rng& rng, int samples) {
  const Rect& b = o.world.bounds();
  for (double d0 : kOffsets)
    for (double d : {d0, -d0})
      for (int k = 0; k < samples; ++k) {
        const double th = k % 4 == 0 ? (k / 4 % 4) * std::numbers::pi / 2 - std::numbers::pi
                                     : rng.uniform(-std::numbers::pi, std::numbers::pi);
        const auto c = corner_offsets(o.world, th);
        double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
        for (const Vec2& p : c) {
          lo_x = std::min(lo_x, p.x);
          hi_x = std::max(hi_x, p.x);
          lo_y = std::min(lo_y, p.y);
          hi_y = std::max(hi_y, p.y);
        }
        const double x = rng.uniform(b.min_x + 0.5, b.max_x - 0.5), y = rng.uniform(b.min_y + 0.5, b.max_y - 0.5);
        o.check(b.min_x + d - lo_x, y, th);
        o.check(b.max_x - d - hi_x, y, th);
        o.check(x, b.min_y + d - lo_y, th);
        o.check(x, b.max_y - d - hi_y, th);
      }
}

// Headings far outside [-pi, pi] and non-finite coordinates, at near-contact positions.
void hostile_poses(Oracle& o) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN(), kInf = INFINITY;
  for (const auto& poly : o.polys) {
    const Vec2 n = outward_normal(poly, 0);
    const Vec2 q{(poly[0].x + poly[1].x) / 2, (poly[0].y + poly[1].y) / 2};
    for (double th0 : {0.0, 1.0, -2.5})
      for (double turns : {0.0, 1.0, -1.0, 2.0, 3.0, 100.0, -1e4, 1e7})
        for (double d : {1e-3, 1e-5, 0.0, -1e-5}) {
          const double th = th0 + turns * 2 * std::numbers::pi;
          const auto c = corner_offsets(o.world, th0);
          const Vec2 low = *std::min_element(c.begin(), c.end(), [&](const Vec2& p, const Vec2& r) {
            return n.x * p.x + n.y * p.y < n.x * r.x + n.y * r.y;
          });
          o.check(q.x + d * n.x - low.x, q.y + d * n.y - low.y, th);
        }
    for (double th : {15.999, 16.0, 16.000001, -16.0, -16.000001, 1e30, kNan, kInf, -kInf}) {
      o.check(q.x + 0.3 * n.x, q.y + 0.3 * n.y, th);
      o.check(q.x, q.y, th);
    }
    for (double v : {kNan, kInf, -kInf, 1e300}) {
      o.check(v, q.y, 0.3);
      o.check(q.x, v, 0.3);
      o.check(v, v, v);
    }
  }
}

void check_world(Oracle& o, std::uint64_t seed, int random_count, int samples) {
  Rng rng(seed);
  random_poses(o, rng, random_count);
  edge_contacts(o, rng, /*aligned=*/false, samples);
  edge_contacts(o, rng, /*aligned=*/true, samples);
  vertex_contacts(o, rng, samples);
  wall_contacts(o, rng, samples);
  hostile_poses(o);
  EXPECT_EQ(o.mismatches, 0) << "of " << o.poses << " poses";
  EXPECT_EQ(o.rotation_mismatches, 0) << "of " << o.poses << " poses";
}

TEST(WorldOracle, AgreesWithBox2DOnEveryTaskWorld) {
  for (int task = 1; task <= 5; ++task) {
    SCOPED_TRACE("task " + std::to_string(task));
    const Scenario s = testing::load_or_die("scenarios/task" + std::to_string(task) + ".json");
    const ScenarioSetup setup = build_setup(s);
    Oracle o(*setup.world);
    check_world(o, 100 + task, 100000, 100);
    EXPECT_GT(o.poses, 200000);
    EXPECT_GT(o.free, 10000);                 // both answers occur often
    EXPECT_GT(o.poses - o.free, 10000);
    EXPECT_GT(o.near, 10000);                 // many poses lie within the margin: Box2D's turn
    EXPECT_GT(o.box2d_inexact, 100);          // Box2D's float answer is not exact there ...
    EXPECT_LT(o.worst_box2d, 1e-5);           // ... but only within 1e-5 m of contact: margin/10
    std::printf("task %d: %ld poses, %ld free, %ld near, Box2D inexact on %ld, at most %.3g m from contact\n",
                task, o.poses, o.free, o.near, o.box2d_inexact, o.worst_box2d);
  }
}

// Rotated and non-box obstacles (the task worlds hold axis-aligned boxes only), either winding,
// with rotated footprints brought against them by the generators above.
TEST(WorldOracle, AgreesWithBox2DOnRotatedObstacles) {
  const double r3 = std::sqrt(3.0);
  auto turned = [](double cx, double cy, double hx, double hy, double a) {
    std::vector<Vec2> out;
    for (auto [sx, sy] : {std::pair{-1, -1}, std::pair{1, -1}, std::pair{1, 1}, std::pair{-1, 1}})
      out.push_back({cx + std::cos(a) * sx * hx - std::sin(a) * sy * hy, cy + std::sin(a) * sx * hx + std::cos(a) * sy * hy});
    return out;
  };
  std::vector<Vec2> clockwise = turned(2.4, 0.5, 0.2, 0.1, 1.0);
  std::reverse(clockwise.begin(), clockwise.end());
  std::vector<Vec2> hexagon;
  for (int k = 0; k < 6; ++k) hexagon.push_back({2.4 + 0.15 * std::cos(k * std::numbers::pi / 3 + 0.1), 1.5 + 0.15 * std::sin(k * std::numbers::pi / 3 + 0.1)});
  const World w = world_with({
      {{1.1, 0.5}, {1.0, 0.6}, {0.9, 0.5}, {1.0, 0.4}},               // diamond
      turned(0.6, 1.4, 0.195, 0.0975, 0.7),                             // the footprint's own size, turned
      {{1.5, 1.2}, {1.5 + 0.2, 1.2}, {1.5 + 0.1, 1.2 + 0.1 * r3}},      // equilateral triangle
      clockwise,                                                        // clockwise winding
      hexagon,
      {{1.6, 0.3}, {1.9, 0.32}, {1.62, 0.36}},                          // a sliver
  });
  Oracle o(w);
  check_world(o, 7, 100000, 60);
  EXPECT_GT(o.near, 20000);
  EXPECT_LT(o.worst_box2d, 1e-5);
  std::printf("rotated: %ld poses, %ld free, %ld near, Box2D inexact on %ld, at most %.3g m from contact\n",
              o.poses, o.free, o.near, o.box2d_inexact, o.worst_box2d);
}

// A 1 km world: a float rounding there is up to 6e-5 m and Box2D departs from the exact answer
// up to 1e-4 m from contact, so a fixed 1e-4 m margin would be wrong (the 1.02e-4 m offsets
// catch it); the margin grows with the coordinates to 7.7e-3 m.
TEST(WorldOracle, AgreesWithBox2DFarFromTheOrigin) {
  std::vector<Obstacle> obstacles = {{box(990.0, 990.0, 990.4, 990.2)},
                                     {{{995.1, 995.0}, {995.0, 995.1}, {994.9, 995.0}, {995.0, 994.9}}}};
  const World w(Rect{980, 980, 1000, 1000}, std::move(obstacles), FootprintDef{});
  Oracle o(w);
  check_world(o, 9, 20000, 20);
  EXPECT_LT(o.worst_box2d, 7.7e-4);  // margin / 10
  std::printf("1 km: %ld poses, %ld free, %ld near, Box2D inexact on %ld, at most %.3g m from contact\n",
              o.poses, o.free, o.near, o.box2d_inexact, o.worst_box2d);
}

}  // namespace
}  // namespace rrtbench
