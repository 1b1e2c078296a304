// The shortest path from a pose to a point with free final heading. It is a turn
// followed by a straight (CS), or, when the point lies inside a turning circle, possibly
// two turns (CC, the second longer than a half circle): Bui, Souères, Boissonnat and
// Laumond (1994). Every feasible candidate of both families is built and the shortest
// taken, which needs no case analysis.
//
// Like dubins_length it works with direction vectors in the world frame: each turn is
// the angle between two vectors whose components are algebraic, so the only inverse
// trigonometry is one atan2 per arc, evaluated in pairs (angle_pairs.h).
#include <algorithm>
#include <cmath>

#include "sim/geometry/angle_pairs.h"
#include "sim/geometry/dubins.h"
#include "sim/geometry/dubins_words.h"

namespace csl::sim {
namespace {

using angle_pairs::Pair;

using dubins_detail::cross;
using dubins_detail::kNone;

// An atan2 result (in [-pi, pi]) as a turn in [0, 2 pi), "2 pi minus rounding" as 0.
// Unlike dubins_length's wrap_two_pi this keeps the ternaries: with this kernel's few
// angles their branches are cheaper than the arithmetic (80 against 87 ns a path).
double as_turn(double radians) {
  const double a = radians < 0 ? radians + kTwoPi : radians;
  return a >= kTwoPi - dubins_detail::kFullTurnTolerance ? 0.0 : a;
}

struct Candidate {
  double length = kNone;  // radius units
  double turn1 = 0;       // radians
  double second = 0;      // radius units of straight, or radians of the second turn
  DubinsWord word = DubinsWord::LSL;
  bool second_is_turn = false;
};

void keep_shorter(Candidate& best, const Candidate& c) {
  if (c.length < best.length) best = c;
}

// Two turns: first on side `side` (+1 left, -1 right) around the circle whose centre is
// v away from the point (v = point - centre, |v| = dist in [1, 3]), then the opposite
// turn around a circle 2 away from the first and 1 from the point. `start` is the
// radius direction (centre to vehicle) at the start. Both solutions of the triangle.
void turn_turn(double vx, double vy, double dist, int side, double start_x, double start_y,
               Candidate& best) {
  // Angle at the first centre between v and the centre-to-centre direction e.
  const double cos_g = std::clamp((3 + dist * dist) / (4 * dist), -1.0, 1.0);
  const double sin_g = std::sqrt(std::max(0.0, 1 - cos_g * cos_g));
  const double ux = vx / dist, uy = vy / dist;
  for (const double sign : {1.0, -1.0}) {
    const double ex = ux * cos_g - sign * uy * sin_g, ey = uy * cos_g + sign * ux * sin_g;
    // The point relative to the second centre (first centre + 2e), in radius units.
    const double wx = vx - 2 * ex, wy = vy - 2 * ey;
    // First turn: from the start radius to e; second, the other way, from -e to w.
    const Pair turns = angle_pairs::atan2({cross(start_x, start_y, ex, ey), cross(-ex, -ey, wx, wy)},
                                          {start_x * ex + start_y * ey, -ex * wx - ey * wy});
    Candidate c;
    c.turn1 = as_turn(side * turns.first);
    c.second = as_turn(-side * turns.second);
    c.length = c.turn1 + c.second;
    c.word = side > 0 ? DubinsWord::LRL : DubinsWord::RLR;
    c.second_is_turn = true;
    keep_shorter(best, c);
  }
}

}  // namespace

PointPath dubins_to_point(const Pose& from, const Vec2& to, double radius) {
  return dubins_to_point(PreparedPose(from), to, radius);
}

PointPath dubins_to_point(const PreparedPose& from, const Vec2& to, double radius) {
  const double c = from.cos_heading, s = from.sin_heading;
  const double dx = (to.x() - from.position.x()) / radius, dy = (to.y() - from.position.y()) / radius;
  // The point relative to the left (side +1) and right (side -1) circles' centres,
  // from + side * (-s, c).
  const double lx = dx + s, ly = dy - c, rx = dx - s, ry = dy + c;
  const double l_dist2 = lx * lx + ly * ly, r_dist2 = rx * rx + ry * ry;
  // Turn then straight: the straight (length L) leaves the circle tangentially towards
  // the point, in direction v turned by +-asin(1 / |v|) (left +, right -), whose sine
  // and cosine are 1 / |v| and L / |v|. The turn is the angle from the heading to it.
  const double l_len = std::sqrt(std::max(0.0, l_dist2 - 1)), r_len = std::sqrt(std::max(0.0, r_dist2 - 1));
  const double lax = lx * l_len - ly, lay = ly * l_len + lx;
  const double rax = rx * r_len + ry, ray = ry * r_len - rx;
  const Pair turn = angle_pairs::atan2({cross(c, s, lax, lay), cross(rax, ray, c, s)},
                                       {c * lax + s * lay, c * rax + s * ray});
  // Exact tangencies (the point on a turning circle) round to either side: within the
  // tolerance the candidate exists (dubins_words.h).
  constexpr double kOnCircle = 1 - dubins_detail::kExistenceTolerance;
  constexpr double kThreeRadii = 9 + dubins_detail::kExistenceTolerance;
  Candidate best;
  if (l_dist2 >= kOnCircle) {
    const double t = as_turn(turn.first);
    keep_shorter(best, {t + l_len, t, l_len, DubinsWord::LSL, false});
  }
  if (r_dist2 >= kOnCircle) {
    const double t = as_turn(turn.second);
    keep_shorter(best, {t + r_len, t, r_len, DubinsWord::RSR, false});
  }
  // Two turns, when the point is 1 to 3 radii from a circle's centre. The start radius
  // (centre to vehicle) is -side * (-s, c).
  if (l_dist2 >= kOnCircle && l_dist2 <= kThreeRadii) turn_turn(lx, ly, std::sqrt(l_dist2), 1, s, -c, best);
  if (r_dist2 >= kOnCircle && r_dist2 <= kThreeRadii) turn_turn(rx, ry, std::sqrt(r_dist2), -1, -s, c, best);

  PointPath result;
  result.path.start = Pose{from.position, normalize_angle(from.heading)};
  result.path.radius = radius;
  result.path.word = best.word;
  result.path.lengths = {best.turn1 * radius, best.second * radius, 0.0};
  result.length = result.path.length();
  // Arriving at the point itself, with the heading the turns leave.
  const int side = best.word == DubinsWord::LSL || best.word == DubinsWord::LRL ? 1 : -1;
  const double second_turn = best.second_is_turn ? -side * best.second : 0.0;
  result.end = Pose{to, normalize_angle(from.heading + side * best.turn1 + second_turn)};
  return result;
}

}  // namespace csl::sim
