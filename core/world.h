#pragma once
// The workspace: a rectangle whose edges are walls, convex obstacles, and the robot's
// rectangular footprint. Collision is tested at a single pose (MSL checks end states only).
#include <memory>
#include <string>
#include <vector>

#include "core/polygon.h"
#include "core/state.h"

namespace rrtbench {

struct Rect {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
};

/// Robot outline: a rectangle on the body's x axis. The state's (x, y) is the reference point
/// on the centreline, `rear_overhang_m` ahead of the rear edge (for the car: the rear axle).
struct FootprintDef {
  double length_m = 0.39;
  double width_m = 0.195;
  double rear_overhang_m = 0.0675;  // (0.39 - 0.255) / 2: equal overhangs front and rear
};

struct Obstacle {
  std::vector<Vec2> polygon;  // convex, validated by polygon_defect
};

/// "MAJOR.MINOR.REVISION" of the Box2D library the world tests collisions with, for manifests.
std::string box2d_version();

class World {
 public:
  /// Preconditions: bounds non-empty, every obstacle polygon passes polygon_defect,
  /// footprint length/width > 0. Violations throw std::invalid_argument.
  World(Rect bounds, std::vector<Obstacle> obstacles, FootprintDef footprint);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  /// True when the footprint at pose (x, y, theta) lies inside the closed bounds rectangle
  /// and overlaps no obstacle. Touching an obstacle counts as overlap.
  /// Contract: the answer is footprint_free_box2d's for every pose, NaN and inf included; an
  /// exact double-precision test decides the poses whose geometry is certain and only the rest
  /// reach Box2D. Allocates nothing.
  bool footprint_free(double x, double y, double theta) const;
  /// footprint_free(x, y, theta), given theta's cos and sin within 1e-12 (a model composed
  /// them): the same answer for every pose. They serve the exact pre-test, whose margins are
  /// far wider; a pose the pre-test cannot decide gets std::cos and std::sin, as always.
  bool footprint_free(double x, double y, double theta, HeadingRotation rotation) const;

  /// The reference decision footprint_free must reproduce: the bounds test, then per obstacle
  /// a bounding-circle reject and Box2D's b2TestOverlap (GJK in float). For the oracle test and
  /// the benchmarks; planners call footprint_free.
  bool footprint_free_box2d(double x, double y, double theta) const;

  const Rect& bounds() const { return bounds_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  const FootprintDef& footprint() const { return footprint_; }
  /// The footprint's four corners at a pose, counter-clockwise from rear right.
  std::vector<Vec2> footprint_corners(double x, double y, double theta) const;

 private:
  struct Shapes;  // the Box2D shapes, behind world.cpp so no other file sees Box2D
  /// exact_rotation: c and s are std::cos(theta) and std::sin(theta); otherwise within 1e-12
  /// of them, and a decision they could change is taken again with those.
  bool free_at(double x, double y, double theta, double c, double s, bool exact_rotation, bool pretest) const;
  Rect bounds_;
  std::vector<Obstacle> obstacles_;
  FootprintDef footprint_;
  std::unique_ptr<const Shapes> shapes_;
  double half_length_, half_width_, centre_offset_, footprint_radius_;
};

}  // namespace rrtbench
