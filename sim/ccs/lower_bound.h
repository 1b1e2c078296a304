#pragma once
// A lower bound on the makespan of any allocation of visit points (docs/CCS.md, "Scale"),
// the yardstick of the improved allocator on instances too large for an exact solver.
// The larger of
//   - the longest nearest-agent visit: each point is visited by some agent, no earlier
//     than its straight-line distance from that agent's start over its speed;
//   - the total work over the fleet: the union of the routes is a forest that joins every
//     point to some agent's start, so the metres flown are at least the minimum spanning
//     tree of the points and one root (the starts merged; a point's edge to it is its
//     distance to the nearest start), and the makespan at least those metres over the sum
//     of the speeds.
// Straight lines bound Dubins paths from below, so it holds for every cost model that
// costs at least the straight line (DubinsCostModel, PointMassCostModel). O(T^2 + T A).
#include "sim/ccs/problem.h"

namespace csl::ccs {

// Seconds; 0 without agents. Tasks that are not visit points (or have no point) are
// left out (the bound stays a bound of the rest).
[[nodiscard]] double makespan_lower_bound(const Problem& problem);

}  // namespace csl::ccs
