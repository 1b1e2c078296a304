#pragma once
// What a curvature-bounded path must fly beyond the straight lines at a visit point it
// passes through (docs/CCS.md, "A lower bound": the turning forest), for the lower bound
// (lower_bound.h). Proofs in turn_excess.cpp.
#include <vector>

#include "sim/geometry/pose.h"

namespace csl::ccs {

// The least metres beyond `distance` a path with turn radius `radius` flies from a pose to
// a line `distance` metres ahead, when its heading is `off_normal` radians (0 to pi) off
// the line's normal: turn towards the normal, then straight (or stop on the line during
// the turn). 0 when heading along the normal; r (phi - sin phi) when distance >= r sin phi.
[[nodiscard]] double line_reach_excess(double off_normal, double distance, double radius);

// row[k] for k < bins (even): a lower bound of the term of a leg between j and q at j (the
// least over the bin's headings at j, bin k = [k, k + 1) 2 pi / bins), the leg flown from j
// to q; flown from q to j, the row turned by pi (row[(k + bins / 2) % bins]).
void turn_excess_row(const sim::Vec2& j, const sim::Vec2& q, double radius, int bins, double* row);

// A lower bound of the metres beyond |a j| + |j b| that two legs a -> j -> b flown as
// curvature-bounded paths (any heading at a and b, one heading through j) take, from the
// half of each leg next to j: the least over the heading at j, in `headings` bins (the
// lower end of each bin's range, so never above the least). 0 when a, j, b are collinear
// in that order; r (pi - 2) for a U-turn between points 2 r or more away.
[[nodiscard]] double turn_excess_lower_bound(const sim::Vec2& a, const sim::Vec2& j,
                                             const sim::Vec2& b, double radius, int headings);

}  // namespace csl::ccs
