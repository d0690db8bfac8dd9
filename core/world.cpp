#include "core/world.h"

#include <box2d/box2d.h>

#include <cmath>
#include <stdexcept>

namespace rrtbench {

struct World::Shapes {
  struct Body {
    b2PolygonShape shape;
    b2Vec2 centre;
    double radius;  // bounding circle around `centre`
  };
  std::vector<Body> bodies;
  b2PolygonShape footprint;  // in the body frame, reference point at the origin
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
  }
  shapes_ = std::move(shapes);
}

bool World::footprint_free(double x, double y, double theta) const {
  const double c = std::cos(theta), s = std::sin(theta);
  const double cx = x + c * centre_offset_, cy = y + s * centre_offset_;
  // Half extents of the rotated rectangle's axis-aligned box.
  const double ex = std::fabs(c) * half_length_ + std::fabs(s) * half_width_;
  const double ey = std::fabs(s) * half_length_ + std::fabs(c) * half_width_;
  if (cx - ex < bounds_.min_x || cx + ex > bounds_.max_x || cy - ey < bounds_.min_y ||
      cy + ey > bounds_.max_y)
    return false;
  b2Transform xf;
  bool have_xf = false;
  for (const Shapes::Body& b : shapes_->bodies) {
    const double dx = cx - b.centre.x, dy = cy - b.centre.y, reach = footprint_radius_ + b.radius;
    if (dx * dx + dy * dy > reach * reach) continue;  // bounding circles apart: cheap reject
    if (!have_xf) {
      xf.Set(b2Vec2(static_cast<float>(x), static_cast<float>(y)), static_cast<float>(theta));
      have_xf = true;
    }
    if (b2TestOverlap(&shapes_->footprint, 0, &b.shape, 0, xf, b2Transform(b2Vec2_zero, b2Rot(0.0f))))
      return false;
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
