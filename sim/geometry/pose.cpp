#include "sim/geometry/pose.h"

#include <cmath>
#include <numbers>

namespace csl::sim {

double normalize_angle(double radians) {
  // Most headings are already within a turn of the range: the same result as below (fmod
  // is exact and returns such an angle unchanged), without the division. -2 pi itself
  // takes fmod's path, which keeps its sign of zero.
  if (radians >= 0 && radians < kTwoPi) return radians;
  if (radians < 0 && radians > -kTwoPi) {
    const double a = radians + kTwoPi;
    return a >= kTwoPi ? 0 : a;
  }
  double a = std::fmod(radians, kTwoPi);
  if (a < 0) a += kTwoPi;
  // fmod of a tiny negative number plus 2*pi rounds to exactly 2*pi.
  if (a >= kTwoPi) a = 0;
  return a;
}

// Aviation yaw: degrees clockwise from north. Planar heading: radians counter-clockwise
// from east. North is heading pi/2, east is yaw 90.
double heading_from_yaw_degrees(double yaw_degrees) {
  return normalize_angle(std::numbers::pi / 2 - yaw_degrees * std::numbers::pi / 180);
}

double yaw_degrees_from_heading(double heading) {
  double yaw = 90 - heading * 180 / std::numbers::pi;
  yaw = std::fmod(yaw, 360.0);
  if (yaw < 0) yaw += 360;
  if (yaw >= 360) yaw = 0;
  return yaw;
}

}  // namespace csl::sim
