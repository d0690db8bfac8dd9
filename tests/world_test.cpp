#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/random.h"
#include "core/world.h"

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

}  // namespace
}  // namespace rrtbench
