#pragma once
// Boustrophedon (back-and-forth) coverage lanes of a simple polygon, convex or not.
//
// Lanes run parallel to the polygon's longest edge (the natural direction for a field
// or a strip, and the one that needs the fewest turns for long thin shapes). Across
// that direction the polygon's extent is cut into n = ceil(extent / width) strips of
// equal spacing (<= width) and one lane runs down the middle of each strip. A lane
// spans the part of the polygon inside its strip (the polygon's edges are clipped to
// the strip and projected onto the lane), so every point of the polygon is within
// spacing/2 <= width/2 of a lane, corners included; where an edge is slanted a lane end
// can lie outside the polygon by up to spacing/2. For a concave polygon a strip can
// hold several separate pieces: one pass flies them all, straight across the gaps.
#include <cstddef>
#include <vector>

#include "ir/primitive_check.h"
#include "sim/geometry/pose.h"

namespace csl::sim {

struct Lane {
  Vec2 from;
  Vec2 to;
};

// One pass per strip, each a list of intervals in increasing order along the lane
// direction. Empty when the polygon has fewer than 3 points or width <= 0. Never more
// than max_lanes strips: a wider area (which the checker refuses at its default,
// ir::PrimitiveLimits) is cut into max_lanes strips wider than `width`, so that no
// primitive makes a route of unbounded size in the Publisher's cycle.
std::vector<std::vector<Lane>> sweep_passes(const std::vector<Vec2>& polygon, double width,
                                            std::size_t max_lanes = ir::PrimitiveLimits{}.max_sweep_lanes);

// The unit direction of the polygon's longest edge (the lane direction).
Vec2 lane_direction(const std::vector<Vec2>& polygon);

// The area a simple polygon encloses (the shoelace formula; either orientation).
double polygon_area(const std::vector<Vec2>& polygon);

}  // namespace csl::sim
