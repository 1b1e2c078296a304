// The shortest path from a pose to a point with free final heading. It is a turn
// followed by a straight (CS), or, when the point lies inside a turning circle, possibly
// two turns (CC, the second longer than a half circle): Bui, Souères, Boissonnat and
// Laumond (1994). Every feasible candidate of both families is built and the shortest
// taken, which needs no case analysis.
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/geometry/dubins.h"
#include "sim/geometry/dubins_words.h"

namespace csl::sim {
namespace {

using dubins_detail::mod_two_pi;

double angle_of(const Vec2& v) { return std::atan2(v.y(), v.x()); }

struct Candidate {
  double turn1 = 0;   // radians
  double second = 0;  // metres of straight, or radians of the second turn
  DubinsWord word = DubinsWord::LSL;
  bool second_is_turn = false;
};

// side = +1 for a left first turn, -1 for right.
void turn_straight(const Pose& from, const Vec2& to, double r, int side, Candidate& best,
                   double& best_length) {
  const double h = from.heading;
  const Vec2 centre = from.position + side * r * Vec2(-std::sin(h), std::cos(h));
  const Vec2 v = to - centre;
  const double dist = v.norm();
  if (dist < r) return;
  const double offset = std::acos(std::min(1.0, r / dist));
  // Angle of the radius at the tangent point, and of the radius at the start.
  const double tangent = angle_of(v) - side * offset;
  const double start = h - side * std::numbers::pi / 2;
  const double turn = mod_two_pi(side * (tangent - start));
  const double straight = std::sqrt(std::max(0.0, dist * dist - r * r));
  const double length = r * turn + straight;
  if (length < best_length) {
    best_length = length;
    best = {turn, straight, side > 0 ? DubinsWord::LSL : DubinsWord::RSR, false};
  }
}

// First turn on side `side`, then the opposite turn ending on the point.
void turn_turn(const Pose& from, const Vec2& to, double r, int side, Candidate& best,
               double& best_length) {
  const double h = from.heading;
  const Vec2 centre = from.position + side * r * Vec2(-std::sin(h), std::cos(h));
  // The second circle's centre is 2r from `centre` and r from the point.
  const Vec2 v = to - centre;
  const double dist = v.norm();
  if (dist > 3 * r || dist < r || dist == 0) return;
  const double base = angle_of(v);
  // Triangle with sides 2r (centre-centre2), dist (centre-point), r (centre2-point).
  const double cos_gamma = (4 * r * r + dist * dist - r * r) / (4 * r * dist);
  const double gamma = std::acos(std::clamp(cos_gamma, -1.0, 1.0));
  const double start = h - side * std::numbers::pi / 2;  // radius angle at the start
  for (const double sign : {1.0, -1.0}) {
    const double switch_angle = base + sign * gamma;  // radius angle at the switch point
    const double turn1 = mod_two_pi(side * (switch_angle - start));
    const Vec2 centre2 = centre + 2 * r * Vec2(std::cos(switch_angle), std::sin(switch_angle));
    // On the second circle the switch point is at angle switch_angle + pi; the second
    // turn goes the other way.
    const double turn2 = mod_two_pi(-side * (angle_of(to - centre2) - (switch_angle + std::numbers::pi)));
    const double length = r * (turn1 + turn2);
    if (length < best_length) {
      best_length = length;
      best = {turn1, turn2, side > 0 ? DubinsWord::LRL : DubinsWord::RLR, true};
    }
  }
}

}  // namespace

PointPath dubins_to_point(const Pose& from, const Vec2& to, double radius) {
  Candidate best;
  double best_length = std::numeric_limits<double>::infinity();
  for (const int side : {1, -1}) {
    turn_straight(from, to, radius, side, best, best_length);
    turn_turn(from, to, radius, side, best, best_length);
  }
  PointPath result;
  result.path.start = from;
  result.path.start.heading = normalize_angle(from.heading);
  result.path.radius = radius;
  result.path.word = best.word;
  result.path.lengths = {best.turn1 * radius,
                         best.second_is_turn ? best.second * radius : best.second, 0.0};
  result.length = result.path.length();
  result.end = result.path.sample(result.length);
  return result;
}

}  // namespace csl::sim
