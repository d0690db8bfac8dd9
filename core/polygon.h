#pragma once
// Convex polygons as scenario files give them, and the checks that keep degenerate ones away
// from Box2D (Debian builds it with asserts: a bad polygon aborts the process).
#include <optional>
#include <string>
#include <vector>

namespace rrtbench {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

struct PolygonLimits {
  int max_vertices = 8;           // b2_maxPolygonVertices
  double min_edge_m = 0.003;      // Box2D welds vertices closer than 2.5 mm
  double min_area_m2 = 1e-6;      // Box2D asserts on (near) zero area
  double min_turn_sine = 1e-6;    // rejects collinear vertices, which Box2D's hull would drop
};

/// Returns why `vertices` is not a simple, strictly convex polygon within `limits`, or nothing
/// if it is. Either winding is accepted.
std::optional<std::string> polygon_defect(const std::vector<Vec2>& vertices,
                                          const PolygonLimits& limits = {});

}  // namespace rrtbench
