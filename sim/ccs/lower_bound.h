#pragma once
// A lower bound on the makespan of any allocation of travel tasks (docs/CCS.md, "A lower
// bound"), the yardstick of the improved allocator on instances too large for an exact
// solver. A task is where the vehicle enters it, its execution (metres flown doing it: 0
// for a visit point, the line's route for a visit line, the lanes and their turns for a
// sweep), and where it leaves it. The largest of
//   - the longest nearest-agent visit: each task is complete no earlier than the shortest
//     path from some agent's pose to where that agent can enter it, plus its execution,
//     over that agent's speed;
//   - the total work over the fleet: every task is executed by some agent, so the fleet
//     flies at least the sum of the executions (each the least over the agents), and the
//     makespan is at least that over the sum of the speeds;
//   - the spanning tree: the routes, with each task's entry and exit joined by its
//     execution, form a forest that joins every task to some agent's start, so the metres
//     flown are at least the total work plus the minimum spanning tree of the tasks' entries
//     and exits and one root (the starts, each joined to it at cost 0; a task's entry and
//     exit always joined), over the sum of the speeds;
//   - the path forest: that forest is made of paths, one per agent at most, so every visit
//     point, entry and exit has at most 2 edges (an entry: its execution and the leg that
//     arrives; an exit: its execution and the leg that leaves) and every start at most
//     one. Lagrangian relaxation of those degree limits (the Held-Karp bound of the TSP,
//     here for open paths from the starts; with entries and exits, the split-node form of
//     the asymmetric TSP): for any penalties pi >= 0, the spanning tree under the edge costs
//     c(u, v) + pi(u) + pi(v), less 2 pi(v) for every node, is below every forest of
//     paths; the penalties are improved by subgradient steps and the best value is kept.
//     Plus the total work, over the sum of the speeds, like the tree.
//   - the turning forest (with turns and a turn radius, on visit points): the path forest
//     with the turns priced. A leg is cut where it first crosses the bisector of its ends;
//     each half must turn from its end's heading towards the other end (turn_excess.h), a
//     term per end and heading bin. A visit point is passed through with one heading: its
//     two ends' bins are opposite. Relaxed: each end takes its least term plus a multiplier
//     of its bin, the multipliers antisymmetric (lambda(k + pi) = -lambda(k), so they
//     cancel when the ends agree) and improved by subgradient steps with the degree
//     penalties; a route's last point turns for nothing, so its penalty is floored at its
//     largest end term. A first leg: the more of its start's half plus the point's end, and
//     the Dubins path less that floor.
//   - with fleet_arrivals (plans DubinsCostModel flies, and no others): the turning forest
//     with that model's arrival headings: a leg into a visit point turns then flies
//     straight where the point is outside both turning circles (a leg longer than 2 turn
//     radii, a shorter one's departures near its chord or its reverse) and otherwise may
//     turn twice, so its arrival bin is limited by its departure bin (fleet_arrival.h);
//     each leg between nearest points priced at its cheaper orientation over the pairs of
//     bins its ends can take, and a first leg at its exact arrival bin.
//   - the route cover (with route_cover_iterations > 0, on visit points; for every model):
//     where the others see one forest for the whole fleet, it sees that each agent flies
//     one route of at most its speed x T. Prizes u >= 0 on the points summing to 1: a
//     plan of makespan T collects 1 on its routes, so T is too short if the most each
//     agent can collect within v_a T metres sums to less. That most is a table over
//     (point, the route's memory there, metres left) of routes that pass a point again
//     only when it is not in their memory (ng-routes: the points near the point they are
//     at that they passed since they last left their neighbourhood) and, with turns, not
//     straight back (first legs as above, the others straight, rounded down to buckets;
//     with turns, the turn at each point passed between nearest points as in the turning
//     forest: both legs' halves next to it); the bound is the least T that reaches 1, for the best u
//     subgradient steps find (the Lagrangian dual of the set-partitioning LP over such
//     routes).
// Legs between tasks are priced as straight lines (a flown path is never shorter), with
// turns those into an entry or out of an exit as Dubins paths onto or from its heading; a
// leg never joins two entries or two exits (no route does). The first leg of a route (from the
// agent's pose, heading fixed) is priced as the shortest curvature-bounded path to the
// task's entry (free final heading at a visit point; the entry's pose on a line or sweep),
// when `turns`. Each part holds for every allocation the vehicles can fly: the proofs are
// in lower_bound.cpp and the files it names, one per part (lower_bound_graph.h lists
// them). O(iterations N (N + A)) time for N = visit points + 2 x other travel tasks (the
// turning forest: plus O(N (N + A) bins)), O(T A + N^2) memory.
#include "sim/ccs/problem.h"

namespace csl::ccs {

struct LowerBoundOptions {
  // true: the Dubins geometry (DubinsCostModel, HeadingGridDubinsCostModel; sim::task_cost):
  // first legs as curvature-bounded paths with the agent's turn radius, executions as the
  // routes sim::task_route flies (a sweep: the least of its four ways), entered and left
  // at those routes' ends. false: straight lines, and every task's execution, entry and
  // exit as the least of what the Dubins and the point-mass model (PointMassCostModel)
  // fly: a bound for both.
  bool turns = true;
  // Subgradient steps of the path forest (0: no path forest, the tree alone). Each is one
  // spanning tree, O(N (N + A)); 100 take ~0.3 s of CPU at 1,000 points x 100 agents.
  int forest_iterations = 100;
  // With turns, a leg into a line's or sweep's entry (onto its heading) or out of its exit
  // is priced as the shortest curvature-bounded path with the fleet's least turn radius,
  // when it is shorter than turning_legs_within metres in a straight line (3 km = 20 turn
  // radii of 150 m: the spanning trees use short legs; O(N^2) Dubins evaluations beyond)
  // and the tasks make at most turning_legs_max_nodes nodes (the legs are kept in an
  // N x N table: 4,000 nodes, 64 MB); otherwise straight lines.
  double turning_legs_within = 3000;
  int turning_legs_max_nodes = 4000;
  // With turns, the turning forest (above): turn_headings heading bins at each visit point
  // (made even; 0: no turning forest; 64 bins of 5.6 degrees price a U-turn 157 m of the
  // 171 m it costs at least; 128 add 0.1 % to the bound at 100 x 10, 0.04 % at
  // 1,000 x 100), each point's ends with its turn_neighbours nearest points and starts
  // priced per bin (the others at the multipliers' least, a lower bound; 16 give what 32
  // give at 1,000 x 100, and 0.1 % less than all at 100 x 10), turning_iterations
  // subgradient steps (300: +0.6 % of the bound against 100 at 100 x 10, +1.3 % at
  // 1,000 x 100; 1,000 add under 0.05 %), and at most turning_forest_max_nodes nodes (its
  // legs are tabled: N x N doubles and floats, 48 MB at 2,000). O(N neighbours bins +
  // iterations (N^2 + N neighbours bins + N A)) time: ~0.05 s of CPU at 100 x 10, ~2 s at
  // 1,000 x 100.
  int turn_headings = 64;
  int turn_neighbours = 16;
  int turning_iterations = 300;
  int turning_forest_max_nodes = 2000;
  // With turns and the turning forest, for plans flown by DubinsCostModel only (not the
  // heading-grid model nor the exact Dubins solver, nor any curvature-bounded flight): a
  // leg into a visit point is that model's shortest path with free final heading, which
  // turns then flies straight where the point is outside both turning circles (every
  // departure heading of a leg longer than 2 turn radii, the fleet's largest; a shorter
  // leg's near its chord or its reverse) and otherwise may turn twice, so its arrival
  // heading is limited by its departure heading (fleet_arrival.h), and the vehicle leaves
  // the point with it; a first leg arrives with the heading that path has.
  // The turning forest then prices each leg between nearest points at the least of its
  // two orientations over the pairs of bins its ends can take, the leg at least the least
  // such path over its departure bin's headings (fleet_arrival.h), for the legs from each
  // point to its fleet_arrival_neighbours nearest (8 give what 16 give at 100 x 10 and
  // 1,000 x 100, 4 0.1 % less; the rest as without the option). Off by default: callers
  // that bound DubinsCostModel's plans turn it on. +2.5 % to the turning forest at
  // 100 x 10, +1.8 % at 1,000 x 100, for ~6 x / ~3 x the bound's CPU (docs/CCS.md), and
  // ~28 N x turn_neighbours x turn_headings bytes more (56 MB at 2,000 points); with at
  // most 4,096 heading bins (more: as without the option). With the route cover and
  // route_cover_turns, on visit points alone (none within a bucket of another) and most
  // points' nearest more than 2 turn radii away (the fleet's largest), it also prices
  // each leg longer than that whole where it leaves, over the headings the leg before it
  // arrives with (within asin(2 R / d) of its chord; docs/CCS.md, "The routes' memory"),
  // and with route_cover_turn_history (below) from those the one before it arrives with;
  // and the turns at each route's first two points, which the first leg reaches with the
  // heading that path has (its second and third legs as flown; docs/CCS.md, "The first
  // two points' turns").
  bool fleet_arrivals = false;
  int fleet_arrival_neighbours = 8;
  // The route cover (above): route_cover_iterations subgradient steps on the prizes (0,
  // the default: no route cover; 100 reach within 0.2 % of what 300 reach at 100 x 10,
  // 20 within 3 %), each one table of route_cover_buckets + 2 budgets by the points:
  // metres rounded down to buckets of the fastest agent's flight in 1.5 x the other
  // parts' bound over that number (~5 m at 100 x 10, ~2 m at 1,000 x 100: a route of ten
  // legs loses under 1 %). Each point's legs to its route_cover_neighbours nearest are
  // priced exactly (a leg beyond them at the nearest beyond, going on from the best
  // point: 24 give 2 % less at 100 x 10, 99 what 64 give). With turns
  // (route_cover_turns, and `turns` and a turn radius) a leg into a point from a point it
  // is among the route_cover_turn_neighbours nearest of pays the turn at it (turn_headings
  // bins) on to its own turning nearest, and the least such turn on to the rest of its
  // nearest (4 give within 0.3 % of 8 and 12 there, for 0.6 x and 0.4 x the time). At
  // most route_cover_max_points visit points (more: the part is 0). Time O(iterations x
  // buckets x points x masks x (2 neighbours + turn neighbours^2)), masks =
  // 2^(route_cover_memory - 1) (below), memory ~5 bytes x buckets x points x masks x
  // (2 + turn neighbours) with turns (480 MB at 1,000 points), x masks without: ~25 s of
  // CPU for 100 steps at 100 x 10 (4 s with straight legs), ~13 minutes at 1,000 x 100
  // (~5-8 minutes straight; docs/CCS.md), so it is for benchmarks and tests.
  int route_cover_iterations = 0;
  // Column generation after those steps (docs/CCS.md, "The cover's LP"):
  // route_cover_lp_steps bisection steps on times up to 8 % above their bound, each of at
  // most route_cover_lp_rounds tables priced under the prizes the routes found so far
  // collect least under; a time priced short of 1 is the bound. 0 (the default): none.
  // 7 steps (a bracket of 0.06 %) take the benchmark's 100 x 10 at the paper's density
  // from the steps' 655.1 s to 661.6 s (seed 5, +1.0 %; what an LP solver, CLP, gave
  // there: 662.0 s), for 1.3 x the CPU of 100 steps alone (91 s against 70 s).
  int route_cover_lp_steps = 0;
  int route_cover_lp_rounds = 30;
  int route_cover_buckets = 2000;
  int route_cover_neighbours = 48;
  int route_cover_turn_neighbours = 4;
  int route_cover_max_points = 1000;
  bool route_cover_turns = true;
  // A route of the cover cannot go to a point among the route_cover_memory - 1 nearest of
  // the point it is at that it passed since it last left their neighbourhood (ng-routes:
  // the state holds that memory; 1: none, so with straight legs a route may even go
  // straight back; values outside 1-9 are clamped). 4 at 100 x 10 (seed 1): +1.4 % with
  // turns, +7.8 % with straight legs on no memory (+1.0 % on forbidding only going
  // straight back); 5 adds 0.2 % for 2-5 x the time (docs/CCS.md, "The routes' memory").
  // The tables grow by 2^(memory - 1): time and memory x ~4 with turns, x ~2.5 with
  // straight legs.
  int route_cover_memory = 4;
  // The turn history, where the fleet's arrivals price the turns (above): 2 (the
  // default), a route's state after two legs in a row to turning nearest also holds the
  // point before the last, and the turn after them is priced over the headings the last
  // leg arrives with from those the one before arrives with (fewer than after it from any
  // heading); 1, not. On at most route_cover_history_max_points points (more: 1), as the
  // table grows by x route_cover_turn_neighbours: 125 MB more at 100 points (4 turning
  // nearest, memory 4), ~3.7 x the CPU; +0.34-0.90 % at 100 x 10 (docs/CCS.md, "The turn
  // history").
  int route_cover_turn_history = 2;
  int route_cover_history_max_points = 200;
};

// Each part in seconds; 0 where it does not apply (no agents, no travel tasks).
struct LowerBoundParts {
  double nearest_visit = 0;
  double total_work = 0;  // never above spanning_tree (which adds the legs); 0 without work
  double spanning_tree = 0;
  double path_forest = 0;
  double turning_forest = 0;  // 0 without visit points, turns or a turn radius
  double route_cover = 0;  // 0 unless LowerBoundOptions::route_cover_iterations > 0
  [[nodiscard]] double makespan() const;
};

// Track tasks (loiter, patrol: a plan ends with one) and tasks without points are left out:
// the bound stays a bound of the rest (leaving out the last task of a route, or one that
// costs nothing, never makes the route's bound dearer).
[[nodiscard]] LowerBoundParts makespan_lower_bound_parts(const Problem& problem,
                                                         const LowerBoundOptions& options = {});
// makespan_lower_bound_parts(...).makespan(): seconds, 0 without agents.
[[nodiscard]] double makespan_lower_bound(const Problem& problem,
                                          const LowerBoundOptions& options = {});

// A cheap lower bound (metres) on flying a travel task other than a visit point from
// `from` with the turn radius, approach and execution (sim::task_cost), for
// DubinsCostModel::lower_bound (the greedy's and the local search's lazy evaluation):
//   visit line  the straight line to its first point plus the polyline's length;
//   sweep area  the straight line to the polygon less half a lane spacing (a lane end is
//               within that of it), plus the lanes (at least the area over the spacing:
//               every strip's part of the area lies within its lane's span times the
//               spacing), plus pi r for each turn between passes (consecutive passes are
//               flown in opposite directions, and turning by pi takes pi r at least);
//               with fewer than 3 points, as a line;
//   others      0.
// O(points), no Dubins path and no lanes computed.
[[nodiscard]] double travel_cost_lower_bound(const sim::Pose& from, const sim::TaskGeometry& task,
                                             double turn_radius);

// Where a travel task can be entered and left, and the least metres executing it takes,
// under either model (DubinsCostModel and PointMassCostModel: the union of their ends, the
// least of their executions, straight lines): a visit point is its point and 0; a line
// its first and last points and its polyline's length; a sweep its ways' ends and its
// first vertex, and the least of its area over the lane width and its ways' straight
// lengths. Empty ends for track tasks and tasks without points (no bound). For the local
// search's bounds of a step after a step (local_search.cpp).
struct TravelTaskEnds {
  std::vector<sim::Vec2> entries, exits;
  double execution = 0;
};
[[nodiscard]] TravelTaskEnds travel_task_ends(const sim::TaskGeometry& task);

}  // namespace csl::ccs
