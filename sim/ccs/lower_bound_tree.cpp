#include "sim/ccs/lower_bound_graph.h"

#include <algorithm>
#include <numbers>

#include "sim/geometry/dubins.h"

// Why the spanning tree is a bound (lower_bound.cpp for the notation and the flown paths):
//   - spanning tree: map each route to edges: its start to its first task's entry, each
//     task's entry to its exit (the execution), each exit to the next task's entry; each
//     start to the root. Every travel task's nodes are covered once, so that is a spanning
//     tree containing every entry-exit edge, and its legs cost at most the metres flown
//     between the tasks (a leg from u's exit to v's entry is at least the straight line
//     between the positions flown, and those positions are among u's exits and v's
//     entries, which the edge's cost minimises over; with turns, a leg into an entry or
//     out of an exit is the part of the flown path between those poses, so at least the
//     shortest curvature-bounded path between them with free heading at a visit point,
//     and with the fleet's least turn radius, which allows every path a larger one
//     allows). So sum M_a >= W + the least spanning
//     tree that keeps those edges. Tasks left out (track tasks end a route; a task
//     without points is flown nowhere) only remove a route's last node or a node where
//     the route does not move: the straight lines around it are no longer than the path.

namespace csl::ccs::lower_bound_internal {
namespace {

// The shortest curvature-bounded leg between u and v in the one direction a route can fly
// it (an exit or a point to an entry or a point): from a visit point the heading is free
// (the reverse of the Dubins path with free final heading from the entry's pose turned
// around), into a visit point the final heading is free, from an exit to an entry both
// are the ways' poses; the least over the candidates.
double dubins_leg(const Graph& g, int u, int v, double radius) {
  if (g.role[u] == Role::Entry || g.role[v] == Role::Exit) std::swap(u, v);  // u flies to v
  double best = kInfinity;
  if (g.role[u] == Role::Point) {
    for (const sim::Pose& to : g.poses[v]) {
      const sim::Pose back{to.position, sim::normalize_angle(to.heading + std::numbers::pi)};
      best = std::min(best, sim::dubins_to_point(back, g.at[u], radius).length);
    }
  } else if (g.role[v] == Role::Point) {
    for (const sim::Pose& from : g.poses[u]) {
      best = std::min(best, sim::dubins_to_point(from, g.at[v], radius).length);
    }
  } else {
    for (const sim::Pose& from : g.poses[u]) {
      const sim::PreparedPose prepared(from);
      for (const sim::Pose& to : g.poses[v]) {
        best = std::min(best, sim::dubins_length(prepared, sim::PreparedPose(to), radius));
      }
    }
  }
  return best;
}

}  // namespace

void price_legs_with_turns(Graph& g, double radius, double within) {
  const int n = g.size();
  g.legs.assign(static_cast<std::size_t>(n) * n, std::numeric_limits<float>::infinity());
  for (int u = 0; u < n; ++u) {
    for (int v = u + 1; v < n; ++v) {
      double d = g.straight_leg(u, v);
      if (d == kInfinity) continue;
      if (d < within && (g.role[u] != Role::Point || g.role[v] != Role::Point)) {
        d = std::max(d, dubins_leg(g, u, v, radius));
      }
      const auto f = static_cast<float>(d * (1 - 1e-6));
      g.legs[static_cast<std::size_t>(u) * n + v] = f;
      g.legs[static_cast<std::size_t>(v) * n + u] = f;
    }
  }
}

double spanning_tree(const Graph& g, const std::vector<double>& pi, std::vector<int>& degree,
                     std::vector<int>* parents) {
  const int n = g.size();
  degree.assign(n + g.starts, 0);
  double tree = 0;
  for (int a = 0; a < g.starts; ++a) {
    tree += pi[n + a];
    degree[n + a] = 1;
  }
  std::vector<double> best(n, kInfinity);
  std::vector<int> parent(n, -1);
  std::vector<bool> in_tree(n, false);
  for (int a = 0; a < g.starts; ++a) {
    const double* leg = &g.first_leg[static_cast<std::size_t>(a) * n];
    for (int i = 0; i < n; ++i) {
      const double c = leg[i] + pi[n + a] + pi[i];
      if (c < best[i]) {
        best[i] = c;
        parent[i] = n + a;
      }
    }
  }
  const bool points_only = g.legs.empty() && g.more.empty() &&
                           std::all_of(g.role.begin(), g.role.end(), [](Role r) { return r == Role::Point; });
  auto relax_from = [&](int from) {
    const double pi_from = pi[from];
    if (points_only) {  // the straight lines alone, as fast as before there were other nodes
      const sim::Vec2 at = g.at[from];
      for (int i = 0; i < n; ++i) {
        if (in_tree[i]) continue;
        const double c = (g.at[i] - at).norm() + pi_from + pi[i];
        if (c < best[i]) {
          best[i] = c;
          parent[i] = from;
        }
      }
      return;
    }
    for (int i = 0; i < n; ++i) {
      if (in_tree[i]) continue;
      const double c = g.leg(from, i) + pi_from + pi[i];
      if (c < best[i]) {
        best[i] = c;
        parent[i] = from;
      }
    }
  };
  int added = 0;
  while (added < n) {
    int next = -1;
    double least = kInfinity;
    for (int i = 0; i < n; ++i) {
      if (!in_tree[i] && best[i] < least) {
        least = best[i];
        next = i;
      }
    }
    if (next < 0) return kInfinity;  // not reachable from any start (cannot happen: entries are)
    in_tree[next] = true;
    tree += least;
    ++degree[next];
    ++degree[parent[next]];
    ++added;
    const int twin = g.twin[next];
    if (twin >= 0 && !in_tree[twin]) {
      in_tree[twin] = true;
      parent[twin] = -1;  // joined by its execution
      tree += pi[next] + pi[twin];
      ++degree[next];
      ++degree[twin];
      ++added;
      relax_from(twin);
    }
    relax_from(next);
  }
  if (parents != nullptr) *parents = std::move(parent);
  return tree;
}

}  // namespace csl::ccs::lower_bound_internal
