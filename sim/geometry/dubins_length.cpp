// dubins_length: the allocator's inner loop, made cheap. It equals
// dubins_shortest(...).length() to within rounding (the tests check it to 1e-9 on
// random poses, 1e-6 m on exact tangencies: docs/FLEET.md) but
// never allocates and needs no normalised angles. It solves every word rather than
// skipping words by lower bounds: on random configurations those branches (and the
// ones inside the C library's atan2 and sincos) mispredicted so often that they cost
// more than the work they saved (docs/PERFORMANCE.md). The words, in pairs:
//  - the vectors between circle centres are algebraic in the headings' sines and
//    cosines and the offset between the poses (no frame to normalise into);
//  - LSL and RSR always exist; their arcs add up to the net turn m or m + 2 pi, and
//    which one is decided by whether the straight's direction lies inside the turn's
//    arc: cross products, no inverse trigonometry;
//  - LSR and RSL need one angle each (the straight's direction is the centre-to-centre
//    direction rotated by an angle whose sine and cosine are algebraic): one atan2 pair;
//  - RLR and LRL exist only when the circles are close (under 4 radii apart): one acos
//    pair and one atan2 pair, only then.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/geometry/angle_pairs.h"
#include "sim/geometry/dubins.h"
#include "sim/geometry/dubins_words.h"

namespace csl::sim {
namespace {

using dubins_detail::as_double;
using dubins_detail::kExistenceTolerance;
using dubins_detail::mod_two_pi;
using dubins_detail::wrap_two_pi;

constexpr double kTolerance = 1e-12;
using dubins_detail::cross;
using dubins_detail::kNone;

// Whether direction (wx, wy) lies on the counter-clockwise arc of size m (< 2 pi) that
// starts at unit direction a and ends at unit direction b. Boundary cases count as
// inside, as the word formulas map an arc of "2 pi minus rounding" to 0.
bool on_ccw_arc(double ax, double ay, double bx, double by, double m, double wx, double wy) {
  const double tol = kTolerance * (std::abs(wx) + std::abs(wy));
  const bool in_small = (cross(ax, ay, wx, wy) >= -tol) & (cross(wx, wy, bx, by) >= -tol) &
                        (wx * (ax + bx) + wy * (ay + by) >= -tol);
  // For an arc over pi: outside the complementary arc from b to a (under pi).
  const bool in_large = !((cross(bx, by, wx, wy) > tol) & (cross(wx, wy, ax, ay) > tol));
  const bool small = m <= std::numbers::pi;
  return (small & in_small) | (!small & in_large);
}

}  // namespace

PreparedPose::PreparedPose(const Pose& pose) : position(pose.position), heading(pose.heading) {
  angle_pairs::Pair sin, cos;
  angle_pairs::sincos({pose.heading, pose.heading}, sin, cos);
  sin_heading = sin.first;
  cos_heading = cos.first;
}

double dubins_length(const Pose& from, const Pose& to, double radius) {
  // Both poses' trigonometry in one call.
  angle_pairs::Pair sin, cos;
  angle_pairs::sincos({from.heading, to.heading}, sin, cos);
  const auto prepared = [](const Pose& pose, double sin_heading, double cos_heading) {
    PreparedPose p;
    p.position = pose.position;
    p.heading = pose.heading;
    p.sin_heading = sin_heading;
    p.cos_heading = cos_heading;
    return p;
  };
  return dubins_length(prepared(from, sin.first, cos.first), prepared(to, sin.second, cos.second),
                       radius);
}

double dubins_length(const PreparedPose& from, const PreparedPose& to, double radius) {
  // Everything in the world frame, in radius units: the offset D, the unit headings u0
  // and u1, and for each word the vector between the centres of its two outer circles
  // (left circle centre: position + (-sin, cos); right: position + (sin, -cos)).
  const double dx = (to.position.x() - from.position.x()) / radius;
  const double dy = (to.position.y() - from.position.y()) / radius;
  const double c0 = from.cos_heading, s0 = from.sin_heading;
  const double c1 = to.cos_heading, s1 = to.sin_heading;
  const double m = mod_two_pi(to.heading - from.heading);  // net left turn
  const double m_right = as_double(m > 0) * (kTwoPi - m);  // net right turn

  // LSL: the straight is the centre-to-centre vector; the arcs add up to m, or m + 2 pi
  // when the straight's direction is not on the left turn from u0 to u1.
  const double lsl_x = dx + s0 - s1, lsl_y = dy + c1 - c0;
  const double lsl = std::sqrt(lsl_x * lsl_x + lsl_y * lsl_y) + m +
                     kTwoPi * as_double(!on_ccw_arc(c0, s0, c1, s1, m, lsl_x, lsl_y));
  // RSR: the mirror image (a right turn from u0 to u1 is a left turn from u1 to u0).
  const double rsr_x = dx + s1 - s0, rsr_y = dy + c0 - c1;
  const double rsr = std::sqrt(rsr_x * rsr_x + rsr_y * rsr_y) + m_right +
                     kTwoPi * as_double(!on_ccw_arc(c1, s1, c0, s0, m_right, rsr_x, rsr_y));
  double best = std::min(lsl, rsr);

  // LSR and RSL: the straight crosses between circles whose centres are W apart, so it
  // exists when |W| >= 2 and is p = sqrt(|W|^2 - 4) long; its direction A is W's turned
  // by +-atan(2 / p) (LSR +, RSL -), a rotation with algebraic sine and cosine (A is
  // not normalised: atan2 does not need it). The first arc t goes from u0 to A (left
  // for LSR, right for RSL); the last arc is t - m (LSR) or t + m (RSL), wrapped.
  const double lsr_x = dx + s0 + s1, lsr_y = dy - c0 - c1;
  const double rsl_x = dx - s0 - s1, rsl_y = dy + c0 + c1;
  const double p2_lsr = lsr_x * lsr_x + lsr_y * lsr_y - 4;
  const double p2_rsl = rsl_x * rsl_x + rsl_y * rsl_y - 4;
  const double p_lsr = std::sqrt(std::max(0.0, p2_lsr)), p_rsl = std::sqrt(std::max(0.0, p2_rsl));
  {
    const double a1x = lsr_x * p_lsr - lsr_y * 2, a1y = lsr_y * p_lsr + lsr_x * 2;
    const double a2x = rsl_x * p_rsl + rsl_y * 2, a2y = rsl_y * p_rsl - rsl_x * 2;
    const angle_pairs::Pair first_arc = angle_pairs::atan2(
        {cross(c0, s0, a1x, a1y), cross(a2x, a2y, c0, s0)}, {c0 * a1x + s0 * a1y, c0 * a2x + s0 * a2y});
    const double t_lsr = wrap_two_pi(first_arc.first), t_rsl = wrap_two_pi(first_arc.second);
    const double lsr = t_lsr + p_lsr + wrap_two_pi(t_lsr - m);
    const double rsl = t_rsl + p_rsl + wrap_two_pi(t_rsl + m);
    // Exact tangencies (a straight of length 0) round to either side: within the
    // tolerance the word exists, with p = 0 (dubins_words.h).
    best = std::min(best, p2_lsr >= -kExistenceTolerance ? lsr : kNone);
    best = std::min(best, p2_rsl >= -kExistenceTolerance ? rsl : kNone);
  }

  // RLR and LRL: outer circles V apart, |V| <= 4; the middle arc is p = 2 pi -
  // acos(1 - |V|^2 / 8), in [pi, 2 pi]; the first arc is t = (angle from V to u0) + p / 2
  // (RLR) or p / 2 - (that angle) (LRL); the outer arcs add up to p - m (RLR) or p + m
  // (LRL), wrapped.
  const double rlr_x = rsr_x, rlr_y = rsr_y, lrl_x = lsl_x, lrl_y = lsl_y;
  const double v2_rlr = rlr_x * rlr_x + rlr_y * rlr_y, v2_lrl = lrl_x * lrl_x + lrl_y * lrl_y;
  constexpr double kCloseLimit = 16 + kExistenceTolerance;
  if (std::min(v2_rlr, v2_lrl) <= kCloseLimit) {
    const angle_pairs::Pair middle =
        angle_pairs::acos({std::max(-1.0, 1 - v2_rlr / 8), std::max(-1.0, 1 - v2_lrl / 8)});
    const double p_rlr = kTwoPi - middle.first, p_lrl = kTwoPi - middle.second;
    const angle_pairs::Pair turn = angle_pairs::atan2(
        {cross(rlr_x, rlr_y, c0, s0), cross(lrl_x, lrl_y, c0, s0)},
        {rlr_x * c0 + rlr_y * s0, lrl_x * c0 + lrl_y * s0});
    const double t_rlr = wrap_two_pi(turn.first + p_rlr / 2);
    const double t_lrl = wrap_two_pi(p_lrl / 2 - turn.second);
    const double rlr = t_rlr + p_rlr + wrap_two_pi(wrap_two_pi(p_rlr - m) - t_rlr);
    const double lrl = t_lrl + p_lrl + wrap_two_pi(p_lrl + m - t_lrl);
    best = std::min(best, v2_rlr <= kCloseLimit ? rlr : kNone);
    best = std::min(best, v2_lrl <= kCloseLimit ? lrl : kNone);
  }
  return best * radius;
}

}  // namespace csl::sim
