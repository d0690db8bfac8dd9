#include "core/metric.h"

#include <numbers>
#include <stdexcept>

namespace rrtbench {
namespace {

Metric kinematic_metric(const MetricParams& params, const StateSpace& space) {
  if (space.dim < 3 || space.is_angle[0] || space.is_angle[1] || !space.is_angle[2])
    throw std::invalid_argument("the kinematic metric needs a state (x, y, theta, ...)");
  Metric m;
  m.dim = space.dim;
  for (int i = 0; i < space.dim; ++i) m.is_angle[i] = space.is_angle[i];
  m.position_count = 2;
  m.position_dims[0] = 0;
  m.position_dims[1] = 1;
  m.position_weight = params.at("position_weight");
  const double wx = space.upper[0] - space.lower[0], wy = space.upper[1] - space.lower[1];
  m.position_scale = std::sqrt(wx * wx + wy * wy);
  m.term_weight[2] = params.at("heading_weight") / std::numbers::pi;
  return m;
}

}  // namespace

std::map<std::string, MetricSpec> builtin_metrics() {
  std::map<std::string, MetricSpec> metrics;
  metrics["kinematic"] = {
      "kinematic",
      "eq. 2-4: position_weight * |dp| / |diagonal of the position bounds| + heading_weight * "
      "|dtheta| / pi",
      {"position_weight", "heading_weight"},
      kinematic_metric};
  return metrics;
}

}  // namespace rrtbench
