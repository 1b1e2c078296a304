#pragma once
// A start for the local search on large batches (docs/CCS.md, "A giant route
// construction"): route first, cluster second, the counterpart of construction.h's
// cluster-first start.
//
//  1. Route. One closed tour through every visit point (giant_tour; with
//     through_vehicles, through the vehicles' positions too, dropped after, so that the
//     route passes every vehicle): nearest neighbour from the first point, then 2-opt
//     with neighbour lists, priced on straight lines plus turn_weight x the turn radius
//     x the heading change at every corner, so that it
//     prefers straight-ish chains (with points ~300 m apart and a 150 m turn radius, a
//     zigzag costs Dubins loops). A 2-opt move reverses a run, which keeps the corners
//     inside it: only the four corners at its two ends change, so a move is priced in O(1).
//  2. Split (split_route). The tour is opened into a path (at its dearest edge, and at
//     `rotations` - 1 more places evenly spaced), and the path is cut into contiguous
//     pieces, each vehicle taking at most one (some none), flown in either direction:
//     a piece's estimated time is the model's cost of reaching its first point from the
//     vehicle's pose plus the model's cost of flying it (the legs of the whole path flown
//     once each way, so the first leg's heading is the path's, not the approach's), over
//     the vehicle's speed. The least makespan is searched by bisection on a time T with a
//     greedy feasibility check with two rules (giant_route.cpp), the better by the
//     estimate kept per opening; of the openings, the split whose plans cost least as
//     flown (cost_orders) is kept.
//
// Work: O(n^2) for the tour's nearest neighbour and neighbour lists (n points), A x n cost
// evaluations and doubles for the approaches (A vehicles), and per opening and bisection
// step a sweep of O(A) candidates per piece, each scanning the points its budget reaches.
//
// Measured (docs/CCS.md, "A giant route construction"): a better start than the greedy at
// 100 x 10 (557 s against 617 s), a worse one at 1,000 x 100 (466 s against 340 s: the
// route flown in Dubins is 2.9 times its straight length, and the vehicles lie unevenly
// along it); the search from it is worse on the mean over 5 instances at both sizes
// (0.3-1.1 % and 1.0-2.3 %), so it is not the default.
//
// Deterministic (no clock, no random numbers). Only for batches whose tasks are all visit
// points (otherwise it returns nothing) and with no prefixes (nothing pinned: the caller,
// improved_allocate, checks); else the caller uses the greedy.
#include <cstdint>
#include <optional>
#include <vector>

#include "sim/ccs/cost_model.h"
#include "sim/ccs/plan.h"
#include "sim/ccs/problem.h"

namespace csl::ccs {

struct GiantRouteOptions {
  double turn_weight = 1;    // the corners' price in the tour, x turn radius x radians
  int neighbours = 10;       // 2-opt candidates per point (its nearest, straight line)
  int max_passes = 50;       // of the 2-opt
  int rotations = 4;         // places the tour is opened for the split
  int bisection_steps = 30;  // of the split's time T
  bool through_vehicles = true;  // the tour passes the vehicles' positions too (dropped after)
};

// The tour of step 1 as indices into `points`, every index once (empty for no points).
// `turn_radius` prices its corners.
[[nodiscard]] std::vector<int> giant_tour(const std::vector<sim::Vec2>& points,
                                          double turn_radius,
                                          const GiantRouteOptions& options = {});

struct RouteSplit {
  TaskOrders orders;          // per agent, a piece of the path (maybe reversed) or nothing
  double estimated_makespan;  // seconds, by the split's estimate (above)
};

// Step 2 on one open path (task indices, each a visit point of problem.tasks): the
// contiguous pieces and who flies them. The legs along the path are costed for
// problem.agents.front()'s turn radius. Adds its cost evaluations to *evaluations if
// given. Nothing for no agents, or a task that is not a visit point.
[[nodiscard]] std::optional<RouteSplit> split_route(const Problem& problem,
                                                    const CostModel& model,
                                                    const std::vector<int>& path,
                                                    const GiantRouteOptions& options = {},
                                                    std::int64_t* evaluations = nullptr);

// Steps 1 and 2: the construction's task orders, or nothing where it does not apply
// (above). Adds its cost evaluations to *evaluations if given.
[[nodiscard]] std::optional<TaskOrders> giant_route_construct(
    const Problem& problem, const CostModel& model, const GiantRouteOptions& options = {},
    std::int64_t* evaluations = nullptr);

}  // namespace csl::ccs
