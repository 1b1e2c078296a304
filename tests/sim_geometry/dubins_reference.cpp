#include "dubins_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace csl::sim::testing {
namespace {

constexpr double kPi = std::numbers::pi;

double wrap(double a) {
  a = std::fmod(a, 2 * kPi);
  return a < 0 ? a + 2 * kPi : a;
}
double angle_of(const Vec2& v) { return std::atan2(v.y(), v.x()); }
Vec2 centre(const Pose& p, double r, int side) {
  return p.position + side * r * Vec2(-std::sin(p.heading), std::cos(p.heading));
}
// Turning by `side` (+1 left) from heading a to heading b.
double turn(double a, double b, int side) { return wrap(side * (b - a)); }

double csc(const Pose& from, const Pose& to, double r, int s1, int s2) {
  const Vec2 c1 = centre(from, r, s1), c2 = centre(to, r, s2);
  const Vec2 v = c2 - c1;
  const double dist = v.norm();
  double straight = 0, psi = 0;
  if (s1 == s2) {
    straight = dist;
    psi = angle_of(v);
  } else {
    if (dist < 2 * r) return std::numeric_limits<double>::infinity();
    straight = std::sqrt(dist * dist - 4 * r * r);
    psi = angle_of(v) + s1 * std::atan2(2 * r, straight);
  }
  return r * (turn(from.heading, psi, s1) + turn(psi, to.heading, s2)) + straight;
}

double ccc(const Pose& from, const Pose& to, double r, int s) {
  const Vec2 c1 = centre(from, r, s), c2 = centre(to, r, s);
  const Vec2 v = c2 - c1;
  const double dist = v.norm();
  if (dist > 4 * r) return std::numeric_limits<double>::infinity();
  const Vec2 mid = (c1 + c2) / 2;
  const Vec2 normal = dist > 0 ? Vec2(-v.y(), v.x()) / dist : Vec2(1, 0);
  const double h = std::sqrt(std::max(0.0, 4 * r * r - dist * dist / 4));
  double best = std::numeric_limits<double>::infinity();
  for (const double sign : {1.0, -1.0}) {
    const Vec2 c3 = mid + sign * h * normal;
    // Headings at the contact points: radius angle + side * pi/2.
    const double h_a = angle_of(c3 - c1) + s * kPi / 2;
    const double h_b = angle_of(c2 - c3) - s * kPi / 2;
    const double length = r * (turn(from.heading, h_a, s) + turn(h_a, h_b, -s) +
                               turn(h_b, to.heading, s));
    best = std::min(best, length);
  }
  return best;
}

}  // namespace

double reference_dubins_length(const Pose& from, const Pose& to, double radius) {
  double best = std::numeric_limits<double>::infinity();
  for (int s1 : {1, -1}) {
    for (int s2 : {1, -1}) best = std::min(best, csc(from, to, radius, s1, s2));
    best = std::min(best, ccc(from, to, radius, s1));
  }
  return best;
}

}  // namespace csl::sim::testing
