#pragma once
// A lower bound on the makespan of any allocation of visit points (docs/CCS.md, "A lower
// bound at scale"), the yardstick of the improved allocator on instances too large for an
// exact solver. The largest of
//   - the longest nearest-agent visit: each point is visited by some agent, no earlier
//     than the shortest path from that agent's pose to it over its speed;
//   - the spanning tree: the union of the routes is a forest that joins every point to
//     some agent's start, so the metres flown are at least the minimum spanning tree of
//     the points and one root (the starts merged; a point's edge to it is its shortest
//     first leg from any start), and the makespan at least those metres over the sum of
//     the speeds;
//   - the path forest: that forest is made of paths, one per agent at most, so every point
//     has at most 2 edges and every start at most one (the starts are kept apart, each
//     joined to the root at cost 0: at most 2 edges with that one). Lagrangian relaxation
//     of those degree limits (the Held-Karp bound of the TSP, here for open paths from the
//     starts): for any penalties pi >= 0, the spanning tree under the edge costs
//     c(u, v) + pi(u) + pi(v), less 2 pi(v) for every point and start, is below every
//     forest of paths; the penalties are improved by subgradient steps and the best value
//     is kept. Over the sum of the speeds, like the tree.
// Legs between points are priced as straight lines (a flown path is never shorter); the
// first leg of a route (from the agent's pose, heading fixed) as the shortest
// curvature-bounded path with free final heading (sim::dubins_to_point), when `turns`.
// O(iterations T (T + A)) time, O(T A) memory.
#include "sim/ccs/problem.h"

namespace csl::ccs {

struct LowerBoundOptions {
  // The first leg of a route priced as a Dubins path with the agent's turn radius: a bound
  // for every model whose vehicles fly curvature-bounded paths (DubinsCostModel,
  // HeadingGridDubinsCostModel). false: straight lines, a bound for every model that costs
  // at least the straight line (PointMassCostModel too).
  bool turns = true;
  // Subgradient steps of the path forest (0: no path forest, the tree alone). Each is one
  // spanning tree, O(T (T + A)); 100 take ~0.3 s of CPU at 1,000 points x 100 agents.
  int forest_iterations = 100;
};

// Each part in seconds; 0 where it does not apply (no agents, no visit points).
struct LowerBoundParts {
  double nearest_visit = 0;
  double spanning_tree = 0;
  double path_forest = 0;
  [[nodiscard]] double makespan() const;
};

// Tasks that are not visit points (or have no point) are left out (the bound stays a bound
// of the rest).
[[nodiscard]] LowerBoundParts makespan_lower_bound_parts(const Problem& problem,
                                                         const LowerBoundOptions& options = {});
// makespan_lower_bound_parts(...).makespan(): seconds, 0 without agents.
[[nodiscard]] double makespan_lower_bound(const Problem& problem,
                                          const LowerBoundOptions& options = {});

}  // namespace csl::ccs
