#pragma once
// Planar geometry in a local metric frame: x east, y north, metres. Headings are
// radians counter-clockwise from +x (east), normalised to [0, 2*pi). The state documents
// use the aviation convention (yaw in degrees clockwise from north); convert with
// heading_from_yaw_degrees / yaw_degrees_from_heading at that boundary only.
#include <Eigen/Core>

#include <numbers>

namespace csl::sim {

using Vec2 = Eigen::Vector2d;

inline constexpr double kTwoPi = 2 * std::numbers::pi;  // a full turn, radians

struct Pose {
  Vec2 position = Vec2::Zero();
  double heading = 0;  // radians, CCW from east
};

double normalize_angle(double radians);  // into [0, 2*pi)
double heading_from_yaw_degrees(double yaw_degrees);
double yaw_degrees_from_heading(double heading);

}  // namespace csl::sim
