#include "sim/geometry/dubins_words.h"

#include <algorithm>
#include <cmath>

namespace csl::sim::dubins_detail {
namespace {

// The direction of an LSL/RSR straight, the vector (x, y) between the circles' centres.
// When the centres coincide (up to rounding) the straight has length 0 and no direction
// of its own: it is the start heading `alpha`, so that the first arc is 0 and the path
// is the one arc it means, not a direction of rounding noise plus a full turn.
double straight_direction(double y, double x, double alpha) {
  constexpr double kZeroSquared = kExistenceTolerance * kExistenceTolerance;
  return x * x + y * y < kZeroSquared ? alpha : std::atan2(y, x);
}
}  // namespace

Normalised normalise(const Pose& from, const Pose& to, double radius) {
  Normalised n;
  const Vec2 delta = to.position - from.position;
  n.d = delta.norm() / radius;
  const double theta = n.d > 0 ? std::atan2(delta.y(), delta.x()) : 0.0;
  n.alpha = mod_two_pi(from.heading - theta);
  n.beta = mod_two_pi(to.heading - theta);
  n.sa = std::sin(n.alpha);
  n.ca = std::cos(n.alpha);
  n.sb = std::sin(n.beta);
  n.cb = std::cos(n.beta);
  n.cab = n.ca * n.cb + n.sa * n.sb;
  return n;
}

std::array<SegmentType, 3> segments(DubinsWord word) {
  using S = SegmentType;
  switch (word) {
    case DubinsWord::LSL: return {S::Left, S::Straight, S::Left};
    case DubinsWord::RSR: return {S::Right, S::Straight, S::Right};
    case DubinsWord::LSR: return {S::Left, S::Straight, S::Right};
    case DubinsWord::RSL: return {S::Right, S::Straight, S::Left};
    case DubinsWord::RLR: return {S::Right, S::Left, S::Right};
    case DubinsWord::LRL: return {S::Left, S::Right, S::Left};
  }
  return {S::Straight, S::Straight, S::Straight};
}

std::optional<std::array<double, 3>> solve(const Normalised& n, DubinsWord word) {
  const double d = n.d, sa = n.sa, ca = n.ca, sb = n.sb, cb = n.cb, cab = n.cab;
  const double alpha = n.alpha, beta = n.beta;
  switch (word) {
    case DubinsWord::LSL: {
      const double p2 = 2 + d * d - 2 * cab + 2 * d * (sa - sb);
      if (p2 < -kExistenceTolerance) return std::nullopt;
      const double a = straight_direction(cb - ca, d + sa - sb, alpha);
      return std::array{mod_two_pi(a - alpha), std::sqrt(std::max(0.0, p2)), mod_two_pi(beta - a)};
    }
    case DubinsWord::RSR: {
      const double p2 = 2 + d * d - 2 * cab + 2 * d * (sb - sa);
      if (p2 < -kExistenceTolerance) return std::nullopt;
      const double a = straight_direction(ca - cb, d - sa + sb, alpha);
      return std::array{mod_two_pi(alpha - a), std::sqrt(std::max(0.0, p2)), mod_two_pi(a - beta)};
    }
    case DubinsWord::LSR: {
      const double p2 = -2 + d * d + 2 * cab + 2 * d * (sa + sb);
      if (p2 < -kExistenceTolerance) return std::nullopt;
      const double p = std::sqrt(std::max(0.0, p2));
      const double a = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
      return std::array{mod_two_pi(a - alpha), p, mod_two_pi(a - beta)};
    }
    case DubinsWord::RSL: {
      const double p2 = -2 + d * d + 2 * cab - 2 * d * (sa + sb);
      if (p2 < -kExistenceTolerance) return std::nullopt;
      const double p = std::sqrt(std::max(0.0, p2));
      const double a = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
      return std::array{mod_two_pi(alpha - a), p, mod_two_pi(beta - a)};
    }
    case DubinsWord::RLR: {
      const double c_raw = (6 - d * d + 2 * cab + 2 * d * (sa - sb)) / 8;
      if (std::abs(c_raw) > 1 + kExistenceTolerance) return std::nullopt;
      const double c = std::clamp(c_raw, -1.0, 1.0);
      const double p = kTwoPi - std::acos(c);  // in [pi, 2 pi]: not wrapped
      const double t = mod_two_pi(alpha - std::atan2(ca - cb, d - sa + sb) + p / 2);
      return std::array{t, p, mod_two_pi(alpha - beta - t + p)};
    }
    case DubinsWord::LRL: {
      const double c_raw = (6 - d * d + 2 * cab + 2 * d * (sb - sa)) / 8;
      if (std::abs(c_raw) > 1 + kExistenceTolerance) return std::nullopt;
      const double c = std::clamp(c_raw, -1.0, 1.0);
      const double p = kTwoPi - std::acos(c);  // in [pi, 2 pi]: not wrapped
      const double t = mod_two_pi(-alpha - std::atan2(ca - cb, d + sa - sb) + p / 2);
      return std::array{t, p, mod_two_pi(beta - alpha - t + p)};
    }
  }
  return std::nullopt;
}

}  // namespace csl::sim::dubins_detail
