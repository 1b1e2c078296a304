#include "sim/ccs/fleet_arrival.h"

#include <algorithm>
#include <cmath>
#include <numbers>

// Why (r: the turn radius, d: the distance from p to q, d > 2 r):
//   The shortest path with free final heading from (p, theta) to q is a turn then a
//   straight (CS) when q lies outside both turning circles (Bui, Soueres, Boissonnat and
//   Laumond 1994, the result sim/geometry/dubins_point.cpp builds on; the two-turn paths
//   are shorter only inside a circle), and q is: each centre is r from p, so at least
//   d - r > r from q. The turn is an arc of angle alpha (0 <= alpha < 2 pi) from p to its
//   tangent point t, |p t| = 2 r |sin(alpha / 2)| (a chord of the circle), and the path
//   arrives along the straight t -> q (of positive length: |q - centre| > r), so its
//   arrival heading psi is the direction of q - t. The heading turns by +alpha (left) or
//   -alpha (right): psi - theta = +-alpha (mod 2 pi). Offsets from the chord c (the
//   direction of q - p): phi = theta - c, delta = psi - c, so delta - phi = +-alpha and
//   |p t| = 2 r |sin((delta - phi) / 2)| either way.
//   In the triangle p t q the angle at q is |delta| (mod 2 pi, taken in [0, pi]: the angle
//   between q - p and q - t), opposite the side p t, and the side opposite t is p q, so by
//   the law of sines sin |delta| = |p t| sin(angle at t) / d <= |p t| / d; as
//   |p t| <= 2 r < d, the angle at q is smaller than the one at t, so below pi / 2. Hence
//     |delta| < pi / 2 and sin |delta| <= (2 r / d) |sin((delta - phi) / 2)|.
//   For ranges of phi and delta the test relaxes the pair: the least sin |delta| over the
//   arrival range (clipped to |delta| < pi / 2) against the largest |sin(x / 2)| over
//   x = delta - phi in [arrival_low - departure_high, arrival_high - departure_low]
//   (|sin(x / 2)| peaks at x = pi mod 2 pi; away from the peaks its largest is at an end of
//   the range). A pair that satisfies the condition passes the relaxed test, so false
//   means no path. The bound grows with r, so a smaller radius passes too (and d > 2 r
//   holds for it).
//   fleet_leg_least: the same path's length, over a range of departure headings. Put the
//   chord along +x; the right turn's path (centre o = p + r (sin theta, -cos theta)) leaves
//   its circle at t along psi, q - o = S u(psi) + r (sin psi, -cos psi) (t - o is across psi),
//   and turns alpha = theta - psi (mod 2 pi), L_R = r alpha + S. Differentiating q - o in
//   theta (do / dtheta = r u(theta), q fixed) and projecting on u(psi) and its normal gives
//   S' - r psi' = -r cos(alpha) and S psi' = -r sin(alpha), so L_R' = r (1 - psi') + S' =
//   r (1 - cos alpha) >= 0: L_R grows with phi = theta - c on (0, 2 pi) (alpha wraps only
//   at phi = 0, heading at q along the tangent from p), and by symmetry L_L falls. The
//   shortest path with free final heading is the shorter of the two (CS, above), so over
//   [phi_low, phi_high] inside (0, 2 pi) its least is min(L_R(phi_low), L_L(phi_high)), and
//   d (the straight) when the range holds 0. A path with a larger radius is a path with
//   this one's, so the least bounds every vehicle with a radius at least this.

namespace csl::ccs {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2 * std::numbers::pi;

// The length of the turn-then-straight path from (p = 0, heading theta) to q = (d, 0)
// turning to `side` (+1 left, -1 right); q is outside the circle (d > 2 r).
double turn_then_straight(double theta, double d, double r, int side) {
  // The circle's centre, and q from it.
  const double ox = -side * r * std::sin(theta), oy = side * r * std::cos(theta);
  const double vx = d - ox, vy = -oy;
  const double s = std::sqrt(std::max(0.0, vx * vx + vy * vy - r * r));
  // The straight's direction: q - o is s along it and r across it, towards the circle's
  // outside (right of it turning left, left of it turning right).
  const double psi = std::atan2(vy, vx) + side * std::atan2(r, s);
  const double turn = side > 0 ? psi - theta : theta - psi;
  return r * (turn - kTwoPi * std::floor(turn / kTwoPi)) + s;
}

}  // namespace

double fleet_leg_least(double departure_low, double departure_high, double distance, double radius) {
  // The range shifted by whole turns to start in [0, 2 pi).
  const double shift = -kTwoPi * std::floor(departure_low / kTwoPi);
  const double low = departure_low + shift, high = departure_high + shift;
  if (low <= 0 || high >= kTwoPi) return distance * (1 - 1e-9);  // holds the chord's direction
  const double least = std::min(turn_then_straight(low, distance, radius, -1),
                                turn_then_straight(high, distance, radius, 1));
  return std::max(distance, least) * (1 - 1e-9);
}

bool fleet_arrival_possible(double departure_low, double departure_high, double arrival_low,
                            double arrival_high, double distance, double radius) {
  if (!(distance > 2 * radius) || radius <= 0) return true;
  // The arrival range shifted by whole turns so that its middle is in [-pi, pi].
  const double middle = (arrival_low + arrival_high) / 2;
  const double shift = std::remainder(middle, kTwoPi) - middle;
  const double low = arrival_low + shift, high = arrival_high + shift;
  // The least |delta| over it (a range narrower than pi / 2 around a middle in [-pi, pi]
  // holds 0 or none of its other multiples of 2 pi; its ends' offsets wrapped).
  const double least = low <= 0 && high >= 0
                           ? 0.0
                           : std::min(std::abs(std::remainder(low, kTwoPi)), std::abs(std::remainder(high, kTwoPi)));
  if (least >= kPi / 2) return false;
  const double x_low = low - departure_high, x_high = high - departure_low;
  double largest = std::max(std::abs(std::sin(x_low / 2)), std::abs(std::sin(x_high / 2)));
  // A peak x = pi + 2 pi n inside the range.
  if (kPi + kTwoPi * std::ceil((x_low - kPi) / kTwoPi) <= x_high) largest = 1;
  return std::sin(least) <= 2 * radius / distance * largest + 1e-9;
}

}  // namespace csl::ccs
