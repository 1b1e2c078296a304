#pragma once
// How each primitive is flown, as geometry: shared by task_cost (what the allocator
// prices) and the fleet's executor (what a vehicle flies), so the two agree.
//
// A route is a list of poses joined by shortest Dubins paths. A leg of a line or a lane
// is the straight path between two poses with the leg's heading; the turn between two
// legs is the Dubins path from the end of one (its heading) to the next pose:
//   visit line   p0 -> p1 -> ... -> pn; the pose at p_i has the heading of the leg
//                that arrives there (p0: of the first leg).
//   sweep area   the lanes of sweep_passes(), alternating direction; of the four ways
//                to fly them (first pass at either side, either direction) the one
//                with the least approach + execution from `from` is chosen.
//   patrol line  p0 -> ... -> pn -> p(n-1) -> ... -> p0, then again from p1: cyclic.
//   patrol area  the polygon's boundary p0 -> p1 -> ... -> p(n-1) -> p0, cyclic.
// Visit point and loiter point are not routes (free final heading; a circle): see
// dubins_to_point and loiter_entry.
#include <cstddef>
#include <vector>

#include "sim/geometry/dubins.h"
#include "sim/geometry/task_geometry.h"

namespace csl::sim {

struct Route {
  std::vector<Pose> waypoints;
  // Track routes: after the last waypoint, fly to waypoints[cycle_start] and go on.
  bool cyclic = false;
  std::size_t cycle_start = 0;
};

// For visit line, sweep area, patrol line, patrol area; for the others the route of
// their points as a visit line. Empty when the task has no points.
Route task_route(const TaskGeometry& task, const Pose& from, double turn_radius);

// The four ways to fly a sweep's lanes (first pass at either side, either direction), of
// which task_route picks the cheapest from `from`; empty when the area has no lanes (fewer
// than 3 points; task_route then flies its points as a line). For bounds over every way a
// sweep can be flown (sim/ccs/lower_bound.h).
std::vector<Route> sweep_routes(const TaskGeometry& task);

// The sum of the Dubins lengths between consecutive waypoints (one pass, no cycle).
double route_length(const Route& route, double turn_radius);
// The length of the straight legs through `points` in order (0 for fewer than two).
double polyline_length(const std::vector<Vec2>& points);

// Loiter: the circle the vehicle holds, and the shortest way onto it found by sampling
// the entry point around the circle in both directions and refining the best.
struct LoiterEntry {
  Vec2 centre = Vec2::Zero();
  double radius = 0;
  bool counter_clockwise = true;
  DubinsPath approach;  // ends on the circle, tangent to it, in the circling direction
};
LoiterEntry loiter_entry(const Vec2& centre, double radius, const Pose& from,
                         double turn_radius);

// The loiter circle's radius: RADIUS, default the vehicle's turn radius, and never less
// than the turn radius (a tighter circle cannot be flown).
double loiter_radius(const TaskGeometry& task, double turn_radius);
// The sweep lane spacing: WIDTH, default kDefaultSweepWidth.
double sweep_width(const TaskGeometry& task);

}  // namespace csl::sim
