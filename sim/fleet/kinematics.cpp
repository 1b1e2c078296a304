#include "sim/fleet/kinematics.h"

#include <algorithm>
#include <cmath>

namespace csl::sim {

double clamp_turn_rate(double turn_rate, const VehicleParams& params) {
  const double limit = params.max_turn_rate();
  return std::clamp(turn_rate, -limit, limit);
}

Pose integrate_pose(const Pose& pose, double speed, double turn_rate, double dt) {
  const double h = pose.heading;
  Pose out;
  if (std::abs(turn_rate * dt) < 1e-9) {
    out.position = pose.position + speed * dt * Vec2(std::cos(h), std::sin(h));
    out.heading = normalize_angle(h + turn_rate * dt);
    return out;
  }
  const double h2 = h + turn_rate * dt;
  const double r = speed / turn_rate;
  out.position = pose.position + r * Vec2(std::sin(h2) - std::sin(h), std::cos(h) - std::cos(h2));
  out.heading = normalize_angle(h2);
  return out;
}

}  // namespace csl::sim
