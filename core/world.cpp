#include "core/world.h"

#include <box2d/box2d.h>

#include <cmath>
#include <stdexcept>

namespace rrtbench {

// Exactness. Box2D decides overlap in float: the shapes' vertices, the pose and the rotation are
// rounded to float, then GJK reports overlap when its float distance is < 10 * FLT_EPSILON
// (1.2e-6 m; m_radius = 0). footprint_free answers without Box2D only when the double-precision
// geometry is certain by `margin` either way:
//  - apart: some separating axis shows a gap > margin. GJK's distance is measured between
//    points of the float shapes (convex combinations of their vertices), so it is at least the
//    true gap less a few float roundings, far above 1.2e-6 m: Box2D says "free" too (and so
//    does the bounding-circle reject in front of it, when it fires).
//  - overlapping: the one-sided overlap along every edge normal of both polygons exceeds
//    margin, i.e. the penetration depth is > margin (2-D SAT over both polygons' edge normals
//    is exact for convex polygons). Moving a shape by less than margin, as float rounding does,
//    leaves them overlapping, with the origin deep inside their Minkowski difference, where
//    GJK's supports cannot terminate it early: Box2D says "overlap". The bounding circles then
//    overlap by more than margin too, so the reference path reaches Box2D.
// One float rounding moves a point by at most 2^-24 * S, where S bounds every coordinate Box2D
// sees (bounds and obstacle vertices: a footprint past the bounds test lies inside the bounds)
// plus kMaxPretestTheta * reach (rounding theta moves a corner by at most 2^-24 |theta| reach).
// Box2D's float pipeline (rounding vertices and pose, sinf/cosf, b2Mul, GJK's supports and
// barycentric witness points; its hull drops a vertex only where rounding made it collinear)
// costs a few tens of roundings, so
//   margin = max(1e-4 m, 128 * 2^-24 * S).
// On the task worlds S < 9 m, margin = 1e-4 m: over 180 roundings, and 80 times Box2D's own
// 1.2e-6 m threshold. world_test measures how far from contact Box2D's answer ever departs from
// the exact one: 1.3e-6 m on the task worlds, 1.0e-4 m in a 1 km world (margin 7.7e-3 m).
// Poses within margin of contact, with a NaN, or with |theta| above the limit take the
// reference path, the code footprint_free ran before the pre-test existed.
//
// A model may give the heading's cos and sin composed from two rotations (within 1e-12, far
// inside the margin) instead of std::cos and std::sin: the pre-test's verdicts hold for the
// pose as footprint_free would turn it, a bounds test within the margin of a wall is taken
// again with std::cos and std::sin, and so is every pose that reaches Box2D (whose circle
// reject uses the centre), so the answer is the same on every path.
//
// Both verdicts pay: about 0.5% of the planner's pose/obstacle pairs are too close to call;
// without the overlap verdict task 4's checks cost 3.5 times as much. Obstacles are few (<= 4
// in the task scenarios) and scanned in order; a b2DynamicTree over them would pay off only
// with dozens.
namespace {
constexpr double kMaxPretestTheta = 16.0;  // rad; larger angles go to Box2D
constexpr double kMarginFloor = 1e-4;      // m
constexpr double kMarginRoundings = 128.0;
constexpr double kFloatUnit = 0x1p-24;  // float's unit roundoff

// An obstacle for the exact pre-test, in double precision.
struct ExactObstacle {
  double cx, cy, hx, hy;  // axis-aligned bounding box: centre and half extents
  bool is_box;            // the polygon is that box: its edge normals are +-x and +-y
  int first, count;       // otherwise its vertices and edges in the shared arrays
};
struct Edge {
  double nx, ny, offset;  // outward unit normal; the polygon lies where n.p <= offset
};
// The footprint at one pose.
struct FootprintAt {
  double cx, cy;  // centre
  double c, s;    // its axes u = (c, s) and v = (-s, c)
  double hl, hw;  // half extents along u and v
  double ex, ey;  // half extents of its axis-aligned bounding box
};
enum class Verdict { kApart, kOverlap, kTooClose };

ExactObstacle exact_obstacle(const std::vector<Vec2>& poly, std::vector<Vec2>& vertices,
                             std::vector<Edge>& edges) {
  double min_x = INFINITY, min_y = INFINITY, max_x = -INFINITY, max_y = -INFINITY;
  for (const Vec2& p : poly) {
    min_x = std::fmin(min_x, p.x);
    min_y = std::fmin(min_y, p.y);
    max_x = std::fmax(max_x, p.x);
    max_y = std::fmax(max_y, p.y);
  }
  bool is_box = poly.size() == 4;
  for (std::size_t i = 0; is_box && i < 4; ++i) {
    const Vec2 &a = poly[i], &b = poly[(i + 1) % 4];
    is_box = a.x == b.x || a.y == b.y;  // four axis-aligned edges: the polygon is its box
  }
  ExactObstacle o{(min_x + max_x) / 2, (min_y + max_y) / 2, (max_x - min_x) / 2,
                  (max_y - min_y) / 2, is_box, static_cast<int>(vertices.size()), 0};
  if (is_box) return o;
  double area2 = 0.0;  // twice the signed area, > 0 counter-clockwise; either winding is valid
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 &a = poly[i], &b = poly[(i + 1) % poly.size()];
    area2 += a.x * b.y - a.y * b.x;
  }
  const double turn = area2 > 0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 &a = poly[i], &b = poly[(i + 1) % poly.size()];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const double nx = turn * (b.y - a.y) / len, ny = -turn * (b.x - a.x) / len;
    double offset = -INFINITY;  // n.a up to double rounding, which is far below margin
    for (const Vec2& p : poly) offset = std::fmax(offset, nx * p.x + ny * p.y);
    edges.push_back({nx, ny, offset});
    vertices.push_back(a);
  }
  o.count = static_cast<int>(poly.size());
  return o;
}

// Gaps below are one-sided SAT gaps (> 0 apart, < 0 overlapping). Every comparison with the
// margin m is false on NaN, which leaves the verdict kTooClose.

// An axis-aligned box: its edge normals give the bounding-box gaps gx, gy, the footprint's
// axes the gaps gu, gv (the box's half extent along u is hx |c| + hy |s|). Small: inlined.
inline Verdict box_verdict(const ExactObstacle& o, const FootprintAt& f, double m) {
  const double dx = o.cx - f.cx, dy = o.cy - f.cy;
  const double gx = std::fabs(dx) - (o.hx + f.ex), gy = std::fabs(dy) - (o.hy + f.ey);
  if (gx > m || gy > m) return Verdict::kApart;
  const double ac = std::fabs(f.c), as = std::fabs(f.s);
  const double gu = std::fabs(f.c * dx + f.s * dy) - (o.hx * ac + o.hy * as) - f.hl;
  const double gv = std::fabs(f.c * dy - f.s * dx) - (o.hx * as + o.hy * ac) - f.hw;
  if (gu > m || gv > m) return Verdict::kApart;
  return gx < -m && gy < -m && gu < -m && gv < -m ? Verdict::kOverlap : Verdict::kTooClose;
}

// Any convex polygon: the bounding boxes as a cheap reject, then the footprint's axes (the
// polygon's vertices projected) and the polygon's own edge normals (the footprint's lowest
// point along n against the offset).
Verdict polygon_verdict(const ExactObstacle& o, const FootprintAt& f, double m,
                        const Vec2* vertices, const Edge* edges) {
  if (std::fabs(o.cx - f.cx) - (o.hx + f.ex) > m || std::fabs(o.cy - f.cy) - (o.hy + f.ey) > m)
    return Verdict::kApart;
  double u_min = INFINITY, u_max = -INFINITY, v_min = INFINITY, v_max = -INFINITY;
  for (int i = o.first; i < o.first + o.count; ++i) {
    const double px = vertices[i].x - f.cx, py = vertices[i].y - f.cy;
    const double u = f.c * px + f.s * py, v = f.c * py - f.s * px;
    u_min = std::fmin(u_min, u);
    u_max = std::fmax(u_max, u);
    v_min = std::fmin(v_min, v);
    v_max = std::fmax(v_max, v);
  }
  const double gu = std::fmax(u_min - f.hl, -f.hl - u_max);
  const double gv = std::fmax(v_min - f.hw, -f.hw - v_max);
  if (gu > m || gv > m) return Verdict::kApart;
  bool deep = gu < -m && gv < -m;
  for (int i = o.first; i < o.first + o.count; ++i) {
    const Edge& e = edges[i];
    const double reach = f.hl * std::fabs(e.nx * f.c + e.ny * f.s) + f.hw * std::fabs(e.ny * f.c - e.nx * f.s);
    const double g = e.nx * f.cx + e.ny * f.cy - reach - e.offset;
    if (g > m) return Verdict::kApart;
    deep = deep && g < -m;
  }
  return deep ? Verdict::kOverlap : Verdict::kTooClose;
}
}  // namespace

struct World::Shapes {
  struct Body {  // Box2D's view of an obstacle: the reference path
    b2PolygonShape shape;
    b2Vec2 centre;
    double radius;  // bounding circle around `centre`
  };
  std::vector<Body> bodies;
  std::vector<ExactObstacle> exact;  // parallel to `bodies`
  std::vector<Vec2> vertices;        // of the obstacles that are not boxes
  std::vector<Edge> edges;
  b2PolygonShape footprint;  // in the body frame, reference point at the origin
  double margin = 0.0;       // see "Exactness"

  Verdict verdict(std::size_t i, const FootprintAt& f) const {
    const ExactObstacle& o = exact[i];
    return o.is_box ? box_verdict(o, f, margin) : polygon_verdict(o, f, margin, vertices.data(), edges.data());
  }

  /// The reference decision for obstacle i: bounding circles, then b2TestOverlap. `xf` is
  /// built from the float pose on first use, as the reference path always did.
  bool box2d_overlap(std::size_t i, double cx, double cy, double footprint_radius, double x,
                     double y, double theta, b2Transform& xf, bool& have_xf) const {
    const Body& b = bodies[i];
    const double dx = cx - b.centre.x, dy = cy - b.centre.y, reach = footprint_radius + b.radius;
    if (dx * dx + dy * dy > reach * reach) return false;  // bounding circles apart: cheap reject
    if (!have_xf) {
      xf.Set(b2Vec2(static_cast<float>(x), static_cast<float>(y)), static_cast<float>(theta));
      have_xf = true;
    }
    return b2TestOverlap(&footprint, 0, &b.shape, 0, xf, b2Transform(b2Vec2_zero, b2Rot(0.0f)));
  }
};

std::string box2d_version() {
  return std::to_string(b2_version.major) + "." + std::to_string(b2_version.minor) + "." +
         std::to_string(b2_version.revision);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

World::World(Rect bounds, std::vector<Obstacle> obstacles, FootprintDef footprint)
    : bounds_(bounds), obstacles_(std::move(obstacles)), footprint_(footprint) {
  if (!(bounds_.max_x > bounds_.min_x && bounds_.max_y > bounds_.min_y))
    throw std::invalid_argument("world bounds are empty");
  if (!(footprint_.length_m > 0.0 && footprint_.width_m > 0.0))
    throw std::invalid_argument("footprint length and width must be positive");
  half_length_ = footprint_.length_m / 2.0;
  half_width_ = footprint_.width_m / 2.0;
  centre_offset_ = half_length_ - footprint_.rear_overhang_m;
  footprint_radius_ = std::hypot(half_length_, half_width_);
  auto shapes = std::make_unique<Shapes>();
  b2PolygonShape& footprint_shape = shapes->footprint;
  footprint_shape.SetAsBox(static_cast<float>(half_length_), static_cast<float>(half_width_),
                            b2Vec2(static_cast<float>(centre_offset_), 0.0f), 0.0f);
  footprint_shape.m_radius = 0.0f;  // the default 1 cm skin would make every 2 cm gap a hit

  for (const Obstacle& o : obstacles_) {
    if (auto defect = polygon_defect(o.polygon)) throw std::invalid_argument(*defect);
    Shapes::Body body;
    std::vector<b2Vec2> pts;
    double cx = 0.0, cy = 0.0;
    for (const Vec2& p : o.polygon) {
      pts.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
      cx += p.x;
      cy += p.y;
    }
    cx /= static_cast<double>(o.polygon.size());
    cy /= static_cast<double>(o.polygon.size());
    body.shape.Set(pts.data(), static_cast<int32>(pts.size()));
    body.shape.m_radius = 0.0f;
    body.centre = b2Vec2(static_cast<float>(cx), static_cast<float>(cy));
    double r = 0.0;
    for (const Vec2& p : o.polygon) r = std::fmax(r, std::hypot(p.x - cx, p.y - cy));
    body.radius = r;
    shapes->bodies.push_back(body);
    shapes->exact.push_back(exact_obstacle(o.polygon, shapes->vertices, shapes->edges));
  }
  // S of "Exactness": every coordinate Box2D sees, plus the reach that rotation rounding acts on.
  double scale = std::fmax(std::fmax(std::fabs(bounds_.min_x), std::fabs(bounds_.max_x)),
                           std::fmax(std::fabs(bounds_.min_y), std::fabs(bounds_.max_y)));
  for (const Obstacle& o : obstacles_)
    for (const Vec2& p : o.polygon) scale = std::fmax(scale, std::fmax(std::fabs(p.x), std::fabs(p.y)));
  const double reach = std::hypot(
      std::fmax(std::fabs(footprint_.rear_overhang_m), std::fabs(footprint_.length_m - footprint_.rear_overhang_m)),
      half_width_);
  shapes->margin = std::fmax(kMarginFloor, kMarginRoundings * kFloatUnit * (scale + kMaxPretestTheta * reach));
  shapes_ = std::move(shapes);
}

bool World::footprint_free(double x, double y, double theta) const {
  return free_at(x, y, theta, std::cos(theta), std::sin(theta), /*exact_rotation=*/true, /*pretest=*/true);
}

bool World::footprint_free(double x, double y, double theta, HeadingRotation rotation) const {
  return free_at(x, y, theta, rotation.cos, rotation.sin, /*exact_rotation=*/false, /*pretest=*/true);
}

bool World::footprint_free_box2d(double x, double y, double theta) const {
  return free_at(x, y, theta, std::cos(theta), std::sin(theta), /*exact_rotation=*/true, /*pretest=*/false);
}

bool World::free_at(double x, double y, double theta, double c, double s, bool exact_rotation, bool pretest) const {
  const auto with_exact_rotation = [this, x, y, theta, pretest] {  // the pretest asked for, not the one derived below
    return free_at(x, y, theta, std::cos(theta), std::sin(theta), /*exact_rotation=*/true, pretest);
  };
  const double cx = x + c * centre_offset_, cy = y + s * centre_offset_;
  // Half extents of the rotated rectangle's axis-aligned box.
  const double ex = std::fabs(c) * half_length_ + std::fabs(s) * half_width_;
  const double ey = std::fabs(s) * half_length_ + std::fabs(c) * half_width_;
  // A rotation within 1e-12 moves the box by under 1e-12 m per metre of footprint, far inside
  // the margin: a box within it of a wall (or NaN) is tested again with the exact rotation.
  if (!exact_rotation) {
    const double m = shapes_->margin;
    if (!(std::fabs(cx - ex - bounds_.min_x) > m && std::fabs(bounds_.max_x - (cx + ex)) > m &&
          std::fabs(cy - ey - bounds_.min_y) > m && std::fabs(bounds_.max_y - (cy + ey)) > m))
      return with_exact_rotation();
  }
  if (cx - ex < bounds_.min_x || cx + ex > bounds_.max_x || cy - ey < bounds_.min_y ||
      cy + ey > bounds_.max_y)
    return false;
  // Past the bounds test x and y are finite or NaN; a NaN would be swallowed by fmin/fmax.
  pretest = pretest && std::fabs(theta) <= kMaxPretestTheta && !std::isnan(x + y);
  if (!pretest && !exact_rotation) return with_exact_rotation();
  const FootprintAt f{cx, cy, c, s, half_length_, half_width_, ex, ey};
  b2Transform xf;
  bool have_xf = false;
  for (std::size_t i = 0; i < shapes_->bodies.size(); ++i) {
    if (pretest) {
      switch (shapes_->verdict(i, f)) {
        case Verdict::kApart: continue;
        case Verdict::kOverlap: return false;
        case Verdict::kTooClose:  // Box2D decides, as on the reference path
          if (!exact_rotation) return with_exact_rotation();
          break;
      }
    }
    if (shapes_->box2d_overlap(i, cx, cy, footprint_radius_, x, y, theta, xf, have_xf)) return false;
  }
  return true;
}

std::vector<Vec2> World::footprint_corners(double x, double y, double theta) const {
  const double c = std::cos(theta), s = std::sin(theta);
  const double rear = -footprint_.rear_overhang_m, front = rear + footprint_.length_m;
  std::vector<Vec2> out;
  for (auto [bx, by] : {std::pair{rear, -half_width_}, std::pair{front, -half_width_},
                        std::pair{front, half_width_}, std::pair{rear, half_width_}})
    out.push_back({x + c * bx - s * by, y + s * bx + c * by});
  return out;
}

}  // namespace rrtbench
