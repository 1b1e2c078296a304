#include "sim/fleet/guidance.h"

#include <algorithm>
#include <cmath>

namespace csl::sim {

double default_lookahead(const VehicleParams& params) {
  return std::max(0.3 * params.turn_radius, 4 * params.speed * kIntegrationStep);
}

double pursuit_turn_rate(const Pose& pose, const Vec2& target, const VehicleParams& params) {
  const Vec2 sight = target - pose.position;
  const double distance = sight.norm();
  if (distance < 1e-6) return 0;
  const Vec2 heading(std::cos(pose.heading), std::sin(pose.heading));
  const double sin_eta = (heading.x() * sight.y() - heading.y() * sight.x()) / distance;
  double curvature = 2 * sin_eta / distance;
  // Target behind: turn as hard as allowed, towards it.
  if (heading.dot(sight) < 0) curvature = sin_eta >= 0 ? 1 / params.turn_radius : -1 / params.turn_radius;
  return clamp_turn_rate(params.speed * curvature, params);
}

}  // namespace csl::sim
