#pragma once
// The analytic solution of each Dubins word in the normalised frame (radius 1, start
// at the origin, goal on the +x axis at distance d), after Shkel & Lumelsky (2001),
// "Classification of the Dubins set". Internal to dubins.cpp and dubins_point.cpp.
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "sim/geometry/dubins.h"

namespace csl::sim::dubins_detail {

// The quantities every word needs, computed once per (from, to) pair.
struct Normalised {
  double d = 0;      // distance / radius
  double alpha = 0;  // start heading relative to the line from start to goal
  double beta = 0;   // goal heading relative to that line
  double sa = 0, ca = 0, sb = 0, cb = 0;
  double cab = 0;    // cos(alpha - beta)
};

Normalised normalise(const Pose& from, const Pose& to, double radius);

// The three segment lengths of `word` in radius units, or nothing when the word does
// not exist for this configuration.
std::optional<std::array<double, 3>> solve(const Normalised& n, DubinsWord word);

// Segment types of each word.
std::array<SegmentType, 3> segments(DubinsWord word);

// The tolerances of exact tangencies, in radius units, for poses such as hand-written
// missions give (positions on a grid, headings multiples of pi/4), where a word's
// straight has length exactly 0 or an arc exactly 2 pi in theory and rounding (which
// changes with compile flags: FMA contraction under -march=native) lands on either side:
//  - a word exists when its existence quantity (the squared straight, |V|^2 - 16, ...)
//    is short of the boundary by at most kExistenceTolerance; it is then clamped, so a
//    "straight of length -1e-16" is a straight of length 0, not a missing word;
//  - an arc within kFullTurnTolerance of 2 pi is 0 (a full circle is never part of a
//    shortest path; "2 pi minus rounding" is the straight path it means).
// Both move the path's end by under 1e-6 radius (tests/sim_geometry, lattice test).
inline constexpr double kExistenceTolerance = 1e-9;
inline constexpr double kFullTurnTolerance = 1e-9;

// An angle into [0, 2*pi), with values within kFullTurnTolerance of 2*pi mapped to 0.
inline double mod_two_pi(double radians) {
  double a = radians - kTwoPi * std::floor(radians * (1 / kTwoPi));
  if (a >= kTwoPi - kFullTurnTolerance || a < 0) a = 0;
  return a;
}

// No path (a length that loses every comparison).
inline constexpr double kNone = std::numeric_limits<double>::infinity();

inline double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

// "b ? 1.0 : 0.0" as a conversion: GCC compiles the ternary into a branch, which the
// Dubins kernels' random configurations mispredict.
inline double as_double(bool b) { return static_cast<double>(static_cast<int>(b)); }

// mod_two_pi for an angle known to lie in (-2 pi, 4 pi): one wrap, as arithmetic, no
// floor (which x86-64 without SSE4.1 has no instruction for) and no branch. The form
// dubins_length uses.
inline double wrap_two_pi(double radians) {
  const double a = radians + kTwoPi * (as_double(radians < 0) - as_double(radians >= kTwoPi));
  return as_double((a >= 0) & (a < kTwoPi - kFullTurnTolerance)) * a;
}

}  // namespace csl::sim::dubins_detail
