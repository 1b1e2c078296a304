// dubins_length: the allocator's inner loop, made cheap. It equals
// dubins_shortest(...).length() (the tests check it to 1e-9) but avoids most inverse
// trigonometry and never allocates:
//  - the normalised frame comes from sin/cos of the two headings and the offset vector
//    (no atan2);
//  - for LSL and RSR the two arcs add up to the net turn m or m + 2*pi, and which one is
//    decided by whether the straight's direction lies inside the turn's arc: a pair of
//    cross products, no atan2;
//  - LSR and RSL need one atan2 each (not two: the straight's direction is the tangent
//    direction rotated by an angle whose sine and cosine are algebraic), and are solved
//    only when their lower bound (straight + least turning) can beat the best so far;
//  - the three-arc words exist only when the circles are close (d < 4) and are solved
//    only then, and only when their bound (middle arc >= pi) can win.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/geometry/dubins.h"
#include "sim/geometry/dubins_words.h"

namespace csl::sim {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kTolerance = 1e-12;

double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

// Whether direction (wx, wy) lies on the counter-clockwise arc of size m (< 2 pi) that
// starts at unit direction a and ends at unit direction b. Boundary cases count as
// inside, as the word formulas map an arc of "2 pi minus rounding" to 0.
bool on_ccw_arc(double ax, double ay, double bx, double by, double m, double wx, double wy) {
  const double tol = kTolerance * (std::abs(wx) + std::abs(wy));
  if (m <= std::numbers::pi) {
    return cross(ax, ay, wx, wy) >= -tol && cross(wx, wy, bx, by) >= -tol &&
           wx * (ax + bx) + wy * (ay + by) >= -tol;
  }
  // Outside the complementary arc from b to a, which is smaller than pi.
  return !(cross(bx, by, wx, wy) > tol && cross(wx, wy, ax, ay) > tol);
}

}  // namespace

double dubins_length(const Pose& from, const Pose& to, double radius) {
  const Vec2 delta = (to.position - from.position) / radius;
  const double d = delta.norm();
  // Direction of the line from start to goal (east if they coincide).
  const double ct = d > 0 ? delta.x() / d : 1.0, st = d > 0 ? delta.y() / d : 0.0;
  const double s0 = std::sin(from.heading), c0 = std::cos(from.heading);
  const double s1 = std::sin(to.heading), c1 = std::cos(to.heading);
  // alpha, beta: the headings relative to that line.
  const double ca = c0 * ct + s0 * st, sa = s0 * ct - c0 * st;
  const double cb = c1 * ct + s1 * st, sb = s1 * ct - c1 * st;
  const double cab = ca * cb + sa * sb;
  const double m = dubins_detail::mod_two_pi(to.heading - from.heading);  // net left turn
  const double m_right = m > 0 ? kTwoPi - m : 0.0;                       // net right turn
  const double diff = sa - sb, sum = sa + sb;
  constexpr double kNone = std::numeric_limits<double>::infinity();
  double best = kNone;

  // LSL: arcs t + q = m or m + 2 pi; the straight's direction is (d + sa - sb, cb - ca).
  if (const double p2 = 2 + d * d - 2 * cab + 2 * d * diff; p2 >= 0) {
    const bool inside = on_ccw_arc(ca, sa, cb, sb, m, d + diff, cb - ca);
    best = std::min(best, std::sqrt(p2) + m + (inside ? 0 : kTwoPi));
  }
  // RSR: the mirror image (a clockwise arc from alpha to beta is a counter-clockwise arc
  // from beta to alpha); the straight's direction is (d - sa + sb, ca - cb).
  if (const double p2 = 2 + d * d - 2 * cab - 2 * d * diff; p2 >= 0) {
    const bool inside = on_ccw_arc(cb, sb, ca, sa, m_right, d - diff, ca - cb);
    best = std::min(best, std::sqrt(p2) + m_right + (inside ? 0 : kTwoPi));
  }
  // LSR and RSL: first arc u from alpha to the straight's direction A; the last arc is
  // u - m or u - m + 2 pi (LSR), similarly mirrored for RSL.
  const double reversal = std::min(m, kTwoPi - m);
  if (const double p2 = -2 + d * d + 2 * cab + 2 * d * sum; p2 >= 0) {
    const double p = std::sqrt(p2);
    if (p + reversal < best) {
      // A = atan2(-ca - cb, d + sa + sb) + atan(2 / p).
      const double x = d + sum, y = -ca - cb, n = std::sqrt(p2 + 4);
      const double ax = (x * p - y * 2) / n, ay = (y * p + x * 2) / n;
      const double t = dubins_detail::mod_two_pi(std::atan2(cross(ca, sa, ax, ay), ca * ax + sa * ay));
      const double q = dubins_detail::mod_two_pi(t - m);
      best = std::min(best, t + p + q);
    }
  }
  if (const double p2 = -2 + d * d + 2 * cab - 2 * d * sum; p2 >= 0) {
    const double p = std::sqrt(p2);
    if (p + reversal < best) {
      // A = atan2(ca + cb, d - sa - sb) - atan(2 / p); t = alpha - A, q = beta - A.
      const double x = d - sum, y = ca + cb, n = std::sqrt(p2 + 4);
      const double ax = (x * p + y * 2) / n, ay = (y * p - x * 2) / n;
      const double t = dubins_detail::mod_two_pi(std::atan2(cross(ax, ay, ca, sa), ca * ax + sa * ay));
      const double q = dubins_detail::mod_two_pi(t + m);
      best = std::min(best, t + p + q);
    }
  }
  if (d < 4 && std::numbers::pi < best) {
    const double theta = d > 0 ? std::atan2(st, ct) : 0.0;
    const dubins_detail::Normalised n{d, dubins_detail::mod_two_pi(from.heading - theta),
                                      dubins_detail::mod_two_pi(to.heading - theta),
                                      sa, ca, sb, cb, cab};
    for (DubinsWord word : {DubinsWord::RLR, DubinsWord::LRL}) {
      if (const auto s = dubins_detail::solve(n, word)) best = std::min(best, (*s)[0] + (*s)[1] + (*s)[2]);
    }
  }
  return best * radius;
}

}  // namespace csl::sim
