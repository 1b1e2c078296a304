#include "sim/ccs/lower_bound.h"

#include <algorithm>
#include <vector>

#include "sim/ccs/lower_bound_graph.h"

// Why each part is below the makespan of every allocation the vehicles can fly (T: the
// makespan; agent a flies M_a metres at speed v_a, so M_a <= T v_a and sum M_a <= T sum v):
//   A flown plan is one curvature-bounded path with a continuous heading (every approach
//   is a Dubins path from the previous step's end pose, every line or sweep a chain of
//   Dubins paths between its route's poses), so from the agent's pose to a task's entry
//   it is at least the shortest Dubins path between those poses (Dubins' theorem; free
//   final heading at a visit point) and at least the straight line. The point-mass model
//   flies straight lines, enters a line at its first point and a sweep at its first vertex.
//   - nearest visit: the task completes after the path to its entry plus its execution by
//     the agent that flies it, each at least what the part prices for that agent and that
//     way of flying it; the least over agents and ways is below it.
//   - total work: each task's execution by its agent is at least the least over the agents
//     (the execution depends only on the task and the turn radius: sim::task_route), so
//     sum M_a >= W, the sum of those least executions.
//   - spanning tree, path forest: lower_bound_tree.cpp, lower_bound_path_forest.cpp;
//   - turning forest: lower_bound_turning.cpp;
//   - route cover: lower_bound_route_cover.cpp.
// Every part is scaled by 1 - 1e-9 for rounding.

namespace csl::ccs {

using lower_bound_internal::Graph;
using lower_bound_internal::kInfinity;
using lower_bound_internal::path_forest;
using lower_bound_internal::price_legs_with_turns;
using lower_bound_internal::Role;
using lower_bound_internal::spanning_tree;
using lower_bound_internal::turning_forest;

double LowerBoundParts::makespan() const {
  return std::max({nearest_visit, total_work, spanning_tree, path_forest, turning_forest, route_cover});
}

LowerBoundParts makespan_lower_bound_parts(const Problem& problem,
                                           const LowerBoundOptions& options) {
  LowerBoundParts parts;
  if (problem.agents.empty()) return parts;
  double speeds = 0;
  for (const Agent& a : problem.agents) speeds += a.speed;
  lower_bound_internal::TaskNodes nodes = lower_bound_internal::task_nodes(problem, options);
  Graph& g = nodes.graph;
  if (g.size() == 0) return parts;
  const int n = g.size();
  const double work = nodes.work;
  parts.nearest_visit = nodes.soonest_latest;
  parts.total_work = work / speeds;
  double least_radius = kInfinity;
  for (const Agent& a : problem.agents) least_radius = std::min(least_radius, a.turn_radius);
  if (options.turns && least_radius > 0 && n <= options.turning_legs_max_nodes &&
      std::any_of(g.role.begin(), g.role.end(), [](Role r) { return r != Role::Point; })) {
    price_legs_with_turns(g, least_radius, options.turning_legs_within);
  }
  std::vector<int> degree;
  const std::vector<double> no_penalty(n + g.starts, 0.0);
  const double tree = spanning_tree(g, no_penalty, degree);
  parts.spanning_tree = (tree + work) / speeds;
  if (options.forest_iterations > 0) {
    parts.path_forest =
        (path_forest(g, options.forest_iterations, tree, degree) + work) / speeds;
  }
  parts.route_cover = lower_bound_internal::route_cover(
      g, problem, std::max({parts.nearest_visit, parts.spanning_tree, parts.path_forest}),
      options.turns && least_radius > 0 && options.route_cover_turns ? least_radius : 0, options);
  const bool points = std::any_of(g.role.begin(), g.role.end(), [](Role r) { return r == Role::Point; });
  if (options.turns && least_radius > 0 && options.turn_headings > 0 && points &&
      n <= options.turning_forest_max_nodes) {
    parts.turning_forest =
        (turning_forest(std::move(g), problem, least_radius, options) + work) / speeds;
  }
  // A margin for rounding: a bound must never exceed what it bounds.
  constexpr double kMargin = 1 - 1e-9;
  parts.nearest_visit *= kMargin;
  parts.total_work *= kMargin;
  parts.spanning_tree *= kMargin;
  parts.path_forest *= kMargin;
  parts.turning_forest *= kMargin;
  parts.route_cover *= kMargin;
  return parts;
}

double makespan_lower_bound(const Problem& problem, const LowerBoundOptions& options) {
  return makespan_lower_bound_parts(problem, options).makespan();
}

}  // namespace csl::ccs
