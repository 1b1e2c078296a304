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

namespace csl::ccs {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2 * std::numbers::pi;

}  // namespace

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
