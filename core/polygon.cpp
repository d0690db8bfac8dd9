#include "core/polygon.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace rrtbench {
namespace {

std::string millimetres(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f mm", metres * 1000.0);
  return buf;
}

}  // namespace

std::optional<std::string> polygon_defect(const std::vector<Vec2>& v, const PolygonLimits& limits) {
  const int n = static_cast<int>(v.size());
  if (n < 3) return "polygon has " + std::to_string(n) + " vertices; at least 3 are needed";
  if (n > limits.max_vertices)
    return "polygon has " + std::to_string(n) + " vertices; at most " +
           std::to_string(limits.max_vertices) + " are supported";
  for (const Vec2& p : v)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return "polygon has a non-finite coordinate";
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (std::hypot(v[j].x - v[i].x, v[j].y - v[i].y) < limits.min_edge_m)
        return "vertices " + std::to_string(i) + " and " + std::to_string(j) + " are " +
               millimetres(std::hypot(v[j].x - v[i].x, v[j].y - v[i].y)) +
               " apart; the minimum edge is " + millimetres(limits.min_edge_m);
  // Strict convexity: every turn has the same sign and is not (nearly) straight; the turning
  // angles must add up to one full turn, otherwise the outline crosses itself (a star).
  int sign = 0;
  double turning = 0.0;
  double area2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    const Vec2& c = v[(i + 2) % n];
    const double ex = b.x - a.x, ey = b.y - a.y, fx = c.x - b.x, fy = c.y - b.y;
    const double cross = ex * fy - ey * fx;
    const double sine = cross / (std::hypot(ex, ey) * std::hypot(fx, fy));
    if (std::fabs(sine) < limits.min_turn_sine)
      return "vertices " + std::to_string(i) + ".." + std::to_string((i + 2) % n) +
             " are collinear (degenerate polygon)";
    const int s = cross > 0 ? 1 : -1;
    if (sign == 0) sign = s;
    if (s != sign) return "polygon is not convex (turn direction changes at vertex " +
                          std::to_string((i + 1) % n) + ")";
    turning += std::atan2(cross, ex * fx + ey * fy);
    area2 += a.x * b.y - b.x * a.y;
  }
  if (std::fabs(std::fabs(turning) - 2.0 * std::numbers::pi) > 1e-6)
    return "polygon is self-intersecting (its outline winds more than once)";
  if (std::fabs(area2) / 2.0 < limits.min_area_m2) return "polygon has (nearly) zero area";
  return std::nullopt;
}

}  // namespace rrtbench
