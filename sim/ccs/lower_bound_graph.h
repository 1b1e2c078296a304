#pragma once
// The graph of the tree bounds (lower_bound.h: the spanning tree, the path forest, the
// turning forest) and the steps that compute them. Internal to lower_bound*.cpp. Its
// parts, one file each:
//   lower_bound_nodes.cpp         the tasks' nodes, first legs, soonest completions and
//                                 executions (the nearest visit and the total work),
//                                 and travel_task_ends;
//   lower_bound_tree.cpp          the legs priced with turns, the spanning tree;
//   lower_bound_path_forest.cpp   the path forest's degree penalties;
//   lower_bound_turning.cpp       the turning forest's heading bins and multipliers;
//   lower_bound_route_cover.cpp   the route cover's points and prizes (its tables:
//                                 lower_bound_route_cover.h);
//   lower_bound.cpp               the parts put together, and why each is a bound;
//   travel_cost_lower_bound.cpp   the cost model's cheap bound of one step (no graph).
#include <limits>
#include <vector>

#include "sim/ccs/lower_bound.h"
#include "sim/geometry/route.h"

namespace csl::ccs::lower_bound_internal {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A node of the tree bounds: a visit point (entered and left at once), or a travel task's
// entry or exit. A leg joins an exit (or point) to an entry (or point); no route joins two
// entries or two exits.
enum class Role : unsigned char { Point, Entry, Exit };

// The graph of the tree bounds: nodes 0..n-1 (the tasks' points, entries and exits), the
// agents' starts n..n+A-1, and a root joined to every start at cost 0 (so the starts are
// one root, as in lower_bound.h, but each keeps its own degree: one route, so at most one
// edge to a task).
struct Graph {
  std::vector<sim::Vec2> at;      // each node's position (its first, if it has several)
  std::vector<Role> role;
  std::vector<int> twin;          // an entry's exit and an exit's entry; -1 for a point
  // A visit point (1), flown to with a free final heading, or a one-point line (0: its
  // route's pose fixes the heading) or an entry or exit.
  std::vector<unsigned char> free_arrival;
  // A sweep's entry and exit are each one of several positions (the ends of its four ways,
  // and in the straight-line bound the point-mass model's first vertex): a leg to it costs
  // the least over them. [more_begin[v], more_begin[v + 1]) in `more`; empty: just `at`.
  std::vector<int> more_begin{0};
  std::vector<sim::Vec2> more;
  int starts = 0;
  std::vector<double> first_leg;  // [a * n + v]: metres of start a's first leg to node v
  [[nodiscard]] int size() const { return static_cast<int>(at.size()); }

  int add(const sim::Vec2& position, Role r, const std::vector<sim::Vec2>& others = {},
          bool free = false) {
    at.push_back(position);
    role.push_back(r);
    twin.push_back(-1);
    free_arrival.push_back(free ? 1 : 0);
    more.insert(more.end(), others.begin(), others.end());
    more_begin.push_back(static_cast<int>(more.size()));
    poses.emplace_back();
    return size() - 1;
  }

  // With turns: each entry's and exit's poses (its ways' ends, with their headings); empty
  // for points and in the straight-line bound.
  std::vector<std::vector<sim::Pose>> poses;
  // [u * n + v]: the legs priced with turns (price_legs_with_turns); empty: straight.
  std::vector<float> legs;

  [[nodiscard]] double leg(int u, int v) const {
    return legs.empty() ? straight_leg(u, v) : legs[static_cast<std::size_t>(u) * size() + v];
  }

  // Metres of the straight leg between u and v (either way), infinite if no route has it.
  [[nodiscard]] double straight_leg(int u, int v) const {
    if (role[u] == role[v] && role[u] != Role::Point) return kInfinity;
    double best = (at[u] - at[v]).norm();
    if (more_begin[u] == more_begin[u + 1] && more_begin[v] == more_begin[v + 1]) return best;
    auto each = [&](int w, auto&& f) {
      f(at[w]);
      for (int k = more_begin[w]; k < more_begin[w + 1]; ++k) f(more[k]);
    };
    each(u, [&](const sim::Vec2& p) {
      each(v, [&](const sim::Vec2& q) { best = std::min(best, (p - q).norm()); });
    });
    return best;
  }
};

// The tasks' nodes with their first legs (Graph::first_leg, Graph::starts set; empty
// without travel tasks), the latest of the tasks' soonest completions (seconds: the
// nearest visit) and the total work (metres: the least execution of each task).
struct TaskNodes {
  Graph graph;
  double soonest_latest = 0;
  double work = 0;
};
[[nodiscard]] TaskNodes task_nodes(const Problem& problem, const LowerBoundOptions& options);

// Prices every leg that touches an entry or an exit, and is shorter than `within` in a
// straight line, as the shortest curvature-bounded path with the fleet's least turn
// radius (a vehicle with a smaller radius can fly every path one with a larger can), the
// rest as straight lines; kept as floats a little below the metres (Graph::legs).
void price_legs_with_turns(Graph& g, double radius, double within);

// A minimum spanning tree of the root, the starts and the nodes under the costs
// c(u, v) + pi[u] + pi[v] (pi: nodes, then starts; the root's is 0) that keeps every
// entry-exit edge, by Prim's algorithm from the root, O(n (n + A)): a node's twin joins
// the tree right after it (the kept edge costs its penalties here; its metres, the
// execution, are added by the caller). Every start hangs from the root (its edge there,
// pi[start], is never dearer than one through a node). Returns the tree's cost; degree[v]
// = v's edges in it; parents (if given): each node's parent (a node or n + a for start
// a), -1 for a twin joined by its execution.
[[nodiscard]] double spanning_tree(const Graph& g, const std::vector<double>& pi,
                                   std::vector<int>& degree, std::vector<int>* parents = nullptr);

// The path forest's Lagrangian bound (lower_bound.h), metres of legs (the executions are
// the caller's); at least the plain tree (the penalties start at 0, and the best value is
// kept). Limits: 2 edges per node, 2 per start (the root's and one route).
[[nodiscard]] double path_forest(const Graph& g, int iterations, double plain_tree,
                                 const std::vector<int>& plain_degree);

// The turning forest (lower_bound.h), metres of legs, with the fleet's least turn radius.
[[nodiscard]] double turning_forest(Graph g, const Problem& problem, double radius,
                                    const LowerBoundOptions& options);

// The route cover (lower_bound.h), seconds, 0 where it does not apply; `known`: a bound
// already found (seconds; the first ceiling of the times tried), `radius`: the fleet's
// least turn radius for the turns at the points (0: straight legs). With Graph::first_leg.
[[nodiscard]] double route_cover(const Graph& g, const Problem& problem, double known,
                                 double radius, const LowerBoundOptions& options);

// The metres of a route's straight lines between its poses.
[[nodiscard]] double straight_length(const sim::Route& route);

// The ways a travel task other than a visit point can be flown (sim::task_route): a
// line's one route, a sweep's four (its points as a line when it has no lanes).
[[nodiscard]] std::vector<sim::Route> ways(const sim::TaskGeometry& task);

}  // namespace csl::ccs::lower_bound_internal
