#include "sim/ccs/fleet_arrival.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/geometry/pose.h"

// Why (r: a turn radius, d: the distance from p to q, phi and delta: the departure and
// arrival headings' offsets off the chord c, the direction of q - p; u(a) = (cos a, sin a),
// n(a) = (sin a, -cos a) the right normal):
//   Turns then straight. The turning circles of (p, theta) have their centres r from p
//   across theta, so |q - centre|^2 = d^2 + r^2 -+ 2 r d sin phi (right, left): q is
//   outside both iff |sin phi| < d / (2 r), always for d > 2 r, and for every r <= R if
//   for R. fleet_departure_turns_then_straight checks it over the whole range: the largest
//   |sin phi| there is 1 if the range holds a peak pi / 2 + n pi, else at one of its ends
//   (|sin| is monotone between a zero and a peak), with a margin of 1e-6. Then the
//   shortest path with free final heading is a turn then a straight (CS: Bui, Soueres,
//   Boissonnat and Laumond 1994, the result sim/geometry/dubins_point.cpp builds on; the
//   two-turn paths are shorter only inside a circle), of whatever length (a turn of up to
//   2 pi, a straight S >= 0 however short), and so is what dubins_to_point returns.
//   The arrival, exactly. Turning left the centre is o = p - r n(theta), the vehicle
//   leaves the circle at t = o + r n(psi) along psi (the arrival heading) and flies S to
//   q: q - p = r (n(psi) - n(theta)) + S u(psi). Projected on n(psi) and u(psi), with
//   q - p = d u(c), n(theta).n(psi) = cos(psi - theta), n(theta).u(psi) = -sin(psi - theta)
//   and x = delta - phi = psi - theta:
//     left:  d sin delta =  r (1 - cos x),  S = d cos delta - r sin x >= 0;
//     right: d sin delta = -r (1 - cos x),  S = d cos delta + r sin x >= 0
//   (turning right o = p + r n(theta), t = o - r n(psi)). No step needs d > 2 r, the
//   turn's size or |delta| < pi / 2 (a short leg may turn more than pi and arrive more
//   than pi / 2 off the chord); only the path being CS. fleet_arrival_possible relaxes the
//   pair: over ranges of phi and delta, x is in [arrival_low - departure_high,
//   arrival_high - departure_low] (a representative of it: only sin x and cos x appear),
//   r in [least, largest] (each side linear in r: its extremes at the ends), and each
//   function's exact range over its interval (sin: 1 where it holds a peak pi / 2 + 2 pi n,
//   else at an end; likewise its least, cos and 1 - cos); a side is possible only if its
//   two sides' ranges meet and S's largest is >= 0 (a tolerance of 1e-9 (d + r) for
//   rounding). (It implies the former law-of-sines limit |sin delta| <= (2 r / d)
//   |sin(x / 2)|.) For d > 2 r, moreover, in the triangle p t q the angle at q is |delta|
//   (taken in [0, pi]) and opposite p t, |p t| = 2 r |sin(x / 2)| <= 2 r < d = |p q|, the
//   side opposite t, so that angle is the smaller, below pi / 2, and by the law of sines
//   sin |delta| <= 2 r / d: no arrival more than asin(2 r / d) off the chord (the bound
//   tests only the bins that near, lower_bound_arrivals.cpp).
//   Two turns. Where the departure range fails the check the path may also be two turns
//   (sim::dubins_to_point builds only turn-straight and turn-turn paths, and takes the
//   shortest). Left by some psi_1 - theta then right to psi: q - p = r (n(psi_1) - n(theta))
//   - r (n(psi) - n(psi_1)), so |q - p + r n(theta) + r n(psi)| = 2 r (the second circle's
//   centre q + r n(psi) is 2 r from the first's), which expands (u(c).n(a) = sin(a - c)) to
//     left-right: d^2 + 2 d r (sin phi + sin delta) = 2 r^2 (1 - cos x),
//     right-left: d^2 - 2 d r (sin phi + sin delta) = 2 r^2 (1 - cos x).
//   Relaxed likewise (sin phi + sin delta in the sum of the two ranges; for each r the
//   difference of the sides lies in a range whose ends are concave in r, so their extremes
//   over [least, largest] are at an end or the clamped vertex; tolerance 1e-3 (d + r)^2:
//   dubins_to_point clamps the turn-turn triangle within its existence tolerance, which
//   moves the path's end by up to ~1e-5 r). There a pair is possible if any of the four
//   is. A flown pair passes, so false means no path with a radius in the range.
//   fleet_leg_least: the same path's length, over a range of departure headings. Put the
//   chord along +x; the right turn's path (centre o = p + r (sin theta, -cos theta)) leaves
//   its circle at t along psi, q - o = S u(psi) + r (sin psi, -cos psi) (t - o is across psi),
//   and turns alpha = theta - psi (mod 2 pi), L_R = r alpha + S. Differentiating q - o in
//   theta (do / dtheta = r u(theta), q fixed) and projecting on u(psi) and its normal gives
//   S' - r psi' = -r cos(alpha) and S psi' = -r sin(alpha), so L_R' = r (1 - psi') + S' =
//   r (1 - cos alpha) >= 0 wherever q is outside the circle (S > 0): L_R grows with
//   phi = theta - c on any range of (0, 2 pi) where it is (alpha wraps only at phi = 0,
//   heading at q), and by symmetry L_L falls. Where the range passes
//   fleet_departure_turns_then_straight (every leg of d > 2 r; a short leg near the chord
//   or its reverse) the shortest path with free final heading is the shorter of the two
//   (CS, above), so over [phi_low, phi_high] inside (0, 2 pi) its least is
//   min(L_R(phi_low), L_L(phi_high)), and d (the straight) when the range holds 0. A path
//   with a larger radius is a path with this one's, so the least bounds every vehicle
//   with a radius at least this.

namespace csl::ccs {
namespace {

constexpr double kPi = std::numbers::pi;
using sim::kTwoPi;

// Whether [low, high] holds peak + 2 pi n for some n.
bool holds(double low, double high, double peak) {
  return peak + kTwoPi * std::ceil((low - peak) / kTwoPi) <= high;
}

// The length of the turn-then-straight path from (p = 0, heading theta) to q = (d, 0)
// turning to `side` (+1 left, -1 right); q is outside the circle.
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

bool fleet_departure_turns_then_straight(double departure_low, double departure_high, double distance,
                                         double radius) {
  if (!(distance > 0) || !(radius > 0)) return false;
  const double largest = holds(departure_low, departure_high, kPi / 2) || holds(departure_low, departure_high, -kPi / 2)
                             ? 1.0
                             : std::max(std::abs(std::sin(departure_low)), std::abs(std::sin(departure_high)));
  return 2 * radius * largest < distance * (1 - 1e-6);
}

HeadingRange heading_range(double low, double high) {
  const double sl = std::sin(low), sh = std::sin(high);
  return {holds(low, high, -kPi / 2) ? -1.0 : std::min(sl, sh), holds(low, high, kPi / 2) ? 1.0 : std::max(sl, sh),
          holds(low, high, 0) ? 1.0 : std::max(std::cos(low), std::cos(high))};
}

TurnRange turn_range(double departure_low, double departure_high, double arrival_low, double arrival_high) {
  const double low = arrival_low - departure_high, high = arrival_high - departure_low;
  const double vl = 1 - std::cos(low), vh = 1 - std::cos(high);
  const double sl = std::sin(low), sh = std::sin(high);
  return {holds(low, high, 0) ? 0.0 : std::min(vl, vh), holds(low, high, kPi) ? 2.0 : std::max(vl, vh),
          holds(low, high, -kPi / 2) ? -1.0 : std::min(sl, sh), holds(low, high, kPi / 2) ? 1.0 : std::max(sl, sh)};
}

namespace {

// Whether d^2 + 2 d r s - 2 r^2 v = 0 for some r in [r0, r1], s in [s_low, s_high] and v in
// [v_low, v_high] (v >= 0), within tol: for each r its range is [d^2 + 2 d r s_low -
// 2 r^2 v_high, d^2 + 2 d r s_high - 2 r^2 v_low]; the lower end is concave in r (its least
// at an end of [r0, r1]), the upper one too (its largest at its vertex, clamped, or an end).
bool two_turns_meet(double d, double r0, double r1, double s_low, double s_high, double v_low, double v_high,
                    double tol) {
  const auto lower = [&](double r) { return d * d + 2 * d * r * s_low - 2 * r * r * v_high; };
  const auto upper = [&](double r) { return d * d + 2 * d * r * s_high - 2 * r * r * v_low; };
  double most = std::max(upper(r0), upper(r1));
  if (v_low > 0) most = std::max(most, upper(std::clamp(d * s_high / (2 * v_low), r0, r1)));
  return most >= -tol && std::min(lower(r0), lower(r1)) <= tol;
}

}  // namespace

bool fleet_arrival_possible(const HeadingRange& departure, const HeadingRange& arrival, const TurnRange& turn,
                            double distance, double least_radius, double largest_radius, bool turns_then_straight) {
  const double d = distance, r0 = least_radius, r1 = largest_radius;
  const double tol = 1e-7 * (d + r1);
  const double sin_low = d * arrival.sin_low, sin_high = d * arrival.sin_high, cos_high = d * arrival.cos_high;
  // Left then straight: d sin delta = r (1 - cos x), d cos delta - r sin x >= 0.
  if (sin_high >= r0 * turn.versine_low - tol && r1 * turn.versine_high >= sin_low - tol &&
      cos_high - std::min(r0 * turn.sin_low, r1 * turn.sin_low) >= -tol) {
    return true;
  }
  // Right then straight: d sin delta = -r (1 - cos x), d cos delta + r sin x >= 0.
  if (sin_high >= -r1 * turn.versine_high - tol && -r0 * turn.versine_low >= sin_low - tol &&
      cos_high + std::max(r0 * turn.sin_high, r1 * turn.sin_high) >= -tol) {
    return true;
  }
  if (turns_then_straight) return false;
  // Two turns, left then right: d^2 + 2 d r (sin phi + sin delta) = 2 r^2 (1 - cos x); right
  // then left: the same with -(sin phi + sin delta). A looser tolerance: dubins_to_point
  // clamps the two-turn triangle within its existence tolerance.
  const double tol2 = 1e-3 * (d + r1) * (d + r1);
  const double s_low = departure.sin_low + arrival.sin_low, s_high = departure.sin_high + arrival.sin_high;
  return two_turns_meet(d, r0, r1, s_low, s_high, turn.versine_low, turn.versine_high, tol2) ||
         two_turns_meet(d, r0, r1, -s_high, -s_low, turn.versine_low, turn.versine_high, tol2);
}

bool fleet_arrival_possible(double departure_low, double departure_high, double arrival_low,
                            double arrival_high, double distance, double least_radius, double largest_radius) {
  if (!(distance > 0) || !(largest_radius > 0)) return true;
  return fleet_arrival_possible(heading_range(departure_low, departure_high), heading_range(arrival_low, arrival_high),
                                turn_range(departure_low, departure_high, arrival_low, arrival_high), distance,
                                least_radius, largest_radius,
                                fleet_departure_turns_then_straight(departure_low, departure_high, distance,
                                                                    largest_radius));
}

double fleet_leg_least(double departure_low, double departure_high, double distance, double radius) {
  // The range shifted by whole turns to start in [0, 2 pi).
  const double shift = -kTwoPi * std::floor(departure_low / kTwoPi);
  const double low = departure_low + shift, high = departure_high + shift;
  if (low <= 0 || high >= kTwoPi) return distance * (1 - 1e-9);  // holds the chord's direction
  if (!fleet_departure_turns_then_straight(low, high, distance, radius)) return distance * (1 - 1e-9);
  const double least = std::min(turn_then_straight(low, distance, radius, -1),
                                turn_then_straight(high, distance, radius, 1));
  return std::max(distance, least) * (1 - 1e-9);
}

}  // namespace csl::ccs
