#include "sim/ccs/lower_bound.h"

#include "sim/ccs/turn_excess.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "sim/geometry/dubins.h"
#include "sim/geometry/route.h"
#include "sim/geometry/sweep_lanes.h"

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
//   - path forest: that tree has at most 2 edges at every node but the root (a visit point:
//     in and out; an entry: in and its execution; an exit: its execution and out; a start:
//     the root's and the first leg), so its cost under c + pi(u) + pi(v) less 2 sum pi is
//     at most its cost under c for pi >= 0; the least spanning tree under c + pi is below
//     that.
//   - turning forest: cut every leg where it first crosses the bisector of its ends; each
//     half is at least half the straight line plus its end's term (turn_excess.cpp), the
//     halves disjoint, so a route flies at least its straight legs (or, for a leg touching
//     an entry or exit, the tabled leg whole, its point end's term dropped), its start's
//     term on the first leg, and at every point j it passes through with heading theta in
//     bin k its two ends' terms there: the leg from its previous node a at least
//     row_ja(k + bins/2) (the row of a leg from j, turned by pi), the leg to its next b at
//     least row_jb(k); with lambda_j antisymmetric, lambda_j(k + bins/2) + lambda_j(k) = 0
//     can be added, so the two are at least t_j(a) + t_j(b), t_j(v) = min over bins m of
//     row_jv(m) + lambda_j(m) (for a v beyond the nearest, or an entry or exit, at least
//     lambda_j's least, since rows are >= 0, and for an entry or exit the pair's sum is
//     still at most row_ja(k + bins/2) as lambda's least is at most -lambda_j(k + bins/2)).
//     At its last point j, nothing: the tree's legs there carry t_j(prev) <= F_j, the
//     largest end term (beyond the nearest: at most lambda's largest, the own bin's row
//     being 0), and j has degree 1, so penalties pi_j >= max(0, F_j) take it back in
//     pi_j (degree - 2) (for degree 2 it is 0). A first leg to j carries either the
//     start's half plus t_j(start), or the Dubins path (at most the leg) less max(0, F_j)
//     (at least what j's other leg carries from j's end); both hold, so the more does.
//     So for any lambda, and penalties pi >= the floors (>= 0 elsewhere, as in the path
//     forest), the tree under c + pi less 2 sum pi is below every forest of routes.
// Every part is scaled by 1 - 1e-9 for rounding.

namespace csl::ccs {
namespace {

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
  // A sweep's entry and exit are each one of several positions (the ends of its four ways,
  // and in the straight-line bound the point-mass model's first vertex): a leg to it costs
  // the least over them. [more_begin[v], more_begin[v + 1]) in `more`; empty: just `at`.
  std::vector<int> more_begin{0};
  std::vector<sim::Vec2> more;
  int starts = 0;
  std::vector<double> first_leg;  // [a * n + v]: metres of start a's first leg to node v
  [[nodiscard]] int size() const { return static_cast<int>(at.size()); }

  int add(const sim::Vec2& position, Role r, const std::vector<sim::Vec2>& others = {}) {
    at.push_back(position);
    role.push_back(r);
    twin.push_back(-1);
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

// Prices every leg that touches an entry or an exit, and is shorter than `within` in a
// straight line, as the shortest curvature-bounded path with the fleet's least turn
// radius (a vehicle with a smaller radius can fly every path one with a larger can), the
// rest as straight lines; kept as floats a little below the metres.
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

// A minimum spanning tree of the root, the starts and the nodes under the costs
// c(u, v) + pi[u] + pi[v] (pi: nodes, then starts; the root's is 0) that keeps every
// entry-exit edge, by Prim's algorithm from the root, O(n (n + A)): a node's twin joins
// the tree right after it (the kept edge costs its penalties here; its metres, the
// execution, are added by the caller). Every start hangs from the root (its edge there,
// pi[start], is never dearer than one through a node). Returns the tree's cost; degree[v]
// = v's edges in it.
double spanning_tree(const Graph& g, const std::vector<double>& pi, std::vector<int>& degree,
                     std::vector<int>* parents = nullptr) {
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

// The path forest's Lagrangian bound (lower_bound.h), metres of legs (the executions are
// the caller's); at least the plain tree (the penalties start at 0, and the best value is
// kept). Limits: 2 edges per node, 2 per start (the root's and one route).
double path_forest(const Graph& g, int iterations, double plain_tree,
                   const std::vector<int>& plain_degree) {
  const int n = g.size();
  const int nodes = n + g.starts;
  std::vector<double> pi(nodes, 0.0);
  std::vector<int> degree = plain_degree;
  double best = plain_tree;
  // Step sizes: a fraction of the mean edge, halved whenever the bound has not improved
  // for a while (the classic Held-Karp schedule); penalties stay >= 0 (inequalities).
  // (0.2 of the mean edge and a patience of 10 reach the best value on the benchmark's
  // instances within 0.1 % of what 1,000 iterations reach; tried 0.01-1 and 5-20.)
  double step = 0.2 * plain_tree / std::max(1, n);
  constexpr int kPatience = 10;
  constexpr int kLimit = 2;
  int since_improved = 0;
  for (int k = 0; k < iterations; ++k) {
    // Complementary slackness: every limit holds, and every penalised one with equality.
    bool tight = true;
    for (int v = 0; v < nodes; ++v) {
      tight = tight && degree[v] <= kLimit && (pi[v] == 0 || degree[v] == kLimit);
    }
    if (tight) break;  // the tree is an optimal forest of paths: nothing more to gain
    for (int v = 0; v < nodes; ++v) pi[v] = std::max(0.0, pi[v] + step * (degree[v] - kLimit));
    double value = spanning_tree(g, pi, degree);
    for (int v = 0; v < nodes; ++v) value -= kLimit * pi[v];
    if (value > best * (1 + 1e-12)) {
      best = value;
      since_improved = 0;
    } else if (++since_improved >= kPatience) {
      step /= 2;
      since_improved = 0;
    }
  }
  return best;
}

// The turning forest (lower_bound.h; the proof above): the path forest with every leg's
// terms at the visit points it joins (turn_excess_row), each end choosing its own heading
// bin, the ends' agreement through a point relaxed by antisymmetric multipliers
// lambda_j(k) = -lambda_j(k + bins / 2), improved by subgradient steps with the degree
// penalties (the best value is kept; lambda = 0 is the path forest with the first legs'
// halves). Metres of legs.
double turning_forest(Graph g, const Problem& problem, double radius, const LowerBoundOptions& options) {
  const int n = g.size();
  const int agents = g.starts;
  const int bins = std::max(2, options.turn_headings + options.turn_headings % 2);
  const int half = bins / 2;
  std::vector<int> point_nodes;
  for (int v = 0; v < n; ++v) {
    if (g.role[v] == Role::Point) point_nodes.push_back(v);
  }
  const int np = static_cast<int>(point_nodes.size());
  std::vector<int> point_index(n, -1);
  for (int j = 0; j < np; ++j) point_index[point_nodes[j]] = j;
  auto position = [&](int id) { return id < n ? g.at[id] : problem.agents[id - n].pose.position; };
  // Each point's nearest points and starts (ids: nodes, n + a for a start) with their rows.
  const int near = std::min(options.turn_neighbours, np - 1 + agents);
  std::vector<int> neighbours(static_cast<std::size_t>(np) * near);
  std::vector<double> rows(static_cast<std::size_t>(np) * near * bins);
  {
    std::vector<std::pair<double, int>> by_distance;
    for (int j = 0; j < np; ++j) {
      by_distance.clear();
      const sim::Vec2 at = g.at[point_nodes[j]];
      for (int i = 0; i < np; ++i) {
        if (i != j) by_distance.emplace_back((g.at[point_nodes[i]] - at).squaredNorm(), point_nodes[i]);
      }
      for (int a = 0; a < agents; ++a) {
        by_distance.emplace_back((problem.agents[a].pose.position - at).squaredNorm(), n + a);
      }
      std::partial_sort(by_distance.begin(), by_distance.begin() + near, by_distance.end());
      for (int e = 0; e < near; ++e) {
        const std::size_t slot = static_cast<std::size_t>(j) * near + e;
        neighbours[slot] = by_distance[e].second;
        turn_excess_row(at, position(by_distance[e].second), radius, bins, &rows[slot * bins]);
      }
    }
  }
  const bool all_near = near == np - 1 + agents;
  std::vector<double> base(static_cast<std::size_t>(n) * n);
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) base[static_cast<std::size_t>(u) * n + v] = u == v ? kInfinity : g.leg(u, v);
  }
  // A first leg: its start's half (heading fixed) plus the point's end, or the whole Dubins
  // path less the point's floor.
  const std::vector<double> dubins_first = g.first_leg;
  std::vector<double> start_half(static_cast<std::size_t>(agents) * n, kInfinity);
  for (int a = 0; a < agents; ++a) {
    const sim::Pose& pose = problem.agents[a].pose;
    for (int node : point_nodes) {
      const sim::Vec2 d = g.at[node] - pose.position;
      // The heading's angle off the leg, in [0, pi] (normalize_angle is [0, 2 pi)).
      const double off = std::abs(std::remainder(pose.heading - std::atan2(d.y(), d.x()), 2 * std::numbers::pi));
      start_half[static_cast<std::size_t>(a) * n + node] =
          d.norm() + line_reach_excess(std::max(0.0, off - 1e-12), d.norm() / 2, radius);
    }
  }
  std::vector<double> lambda(static_cast<std::size_t>(np) * half, 0.0);
  auto lam = [&](int j, int k) {
    return k < half ? lambda[static_cast<std::size_t>(j) * half + k]
                    : -lambda[static_cast<std::size_t>(j) * half + k - half];
  };
  std::vector<double> end(static_cast<std::size_t>(np) * near), lowest(np), floor(n + agents, 0.0);
  std::vector<int> choice(static_cast<std::size_t>(np) * near), lowest_bin(np);
  std::vector<double> offset(n), pi(n + agents, 0.0), used, lam_j(bins);
  // A float below d (float rounding is within 6e-8 of it; the infinite stays infinite).
  auto below = [](double d) {
    return d == kInfinity ? std::numeric_limits<float>::infinity() : static_cast<float>(d - 1e-6 * std::abs(d));
  };
  // Where each nearest-slot's pair is in the other point's slots, and each start's slot.
  std::vector<int> reverse(neighbours.size(), -1), start_slot(static_cast<std::size_t>(np) * agents, -1);
  for (int j = 0; j < np; ++j) {
    for (int e = 0; e < near; ++e) {
      const std::size_t slot = static_cast<std::size_t>(j) * near + e;
      const int v = neighbours[slot];
      if (v >= n) {
        start_slot[static_cast<std::size_t>(j) * agents + (v - n)] = static_cast<int>(slot);
        continue;
      }
      const int i = point_index[v];
      for (int f = 0; f < near; ++f) {
        if (neighbours[static_cast<std::size_t>(i) * near + f] == point_nodes[j]) {
          reverse[slot] = i * near + f;
        }
      }
    }
  }
  std::vector<int> degree, parents;
  std::vector<double> grad;  // the multipliers' subgradient, per step
  g.legs.resize(base.size());
  double best = -kInfinity, step = 0;
  constexpr int kPatience = 10;
  int since_improved = 0;
  const int iterations = options.turning_iterations;
  for (int k = 0; k <= iterations; ++k) {
    // Each end's term under lambda: min over the bins of row + lambda; beyond the nearest,
    // at least lambda's least (rows are >= 0), at most its largest (the own bin's row is 0).
    for (int j = 0; j < np; ++j) {
      double lo = kInfinity, hi = -kInfinity;
      for (int b = 0; b < bins; ++b) {
        const double l = lam(j, b);
        lam_j[b] = l;
        if (l < lo) {
          lo = l;
          lowest_bin[j] = b;
        }
        hi = std::max(hi, l);
      }
      lowest[j] = lo;
      double largest = all_near ? -kInfinity : hi;
      for (int e = 0; e < near; ++e) {
        const std::size_t slot = static_cast<std::size_t>(j) * near + e;
        const double* row = &rows[slot * bins];
        double t = kInfinity;
        int c = 0;
        for (int b = 0; b < bins; ++b) {
          const double v = row[b] + lam_j[b];
          if (v < t) {
            t = v;
            c = b;
          }
        }
        end[slot] = t;
        choice[slot] = c;
        largest = std::max(largest, t);
      }
      floor[point_nodes[j]] = std::max(0.0, largest);
    }
    // The legs: straight or tabled, plus each point end's term (lambda's least beyond
    // the nearest, whose terms are added next).
    for (int v = 0; v < n; ++v) offset[v] = point_index[v] >= 0 ? lowest[point_index[v]] : 0.0;
    for (int u = 0; u < n; ++u) {
      const std::size_t row = static_cast<std::size_t>(u) * n;
      for (int v = 0; v < n; ++v) g.legs[row + v] = below(base[row + v] + offset[u] + offset[v]);
    }
    for (int j = 0; j < np; ++j) {
      const int u = point_nodes[j];
      for (int e = 0; e < near; ++e) {
        const std::size_t slot = static_cast<std::size_t>(j) * near + e;
        const int v = neighbours[slot];
        if (v >= n) continue;
        const int back = reverse[slot];  // u among v's nearest, or -1
        const double at_v = back >= 0 ? end[static_cast<std::size_t>(back)] : offset[v];
        const float leg = below(base[static_cast<std::size_t>(u) * n + v] + end[slot] + at_v);
        g.legs[static_cast<std::size_t>(u) * n + v] = g.legs[static_cast<std::size_t>(v) * n + u] = leg;
      }
      for (int a = 0; a < agents; ++a) {
        const int slot = start_slot[static_cast<std::size_t>(j) * agents + a];
        const double t = slot >= 0 ? end[static_cast<std::size_t>(slot)] : lowest[j];
        const std::size_t i = static_cast<std::size_t>(a) * n + u;
        g.first_leg[i] = std::max(dubins_first[i] - floor[u], start_half[i] + t);
      }
    }
    used.assign(n + agents, 0.0);
    for (int v = 0; v < n + agents; ++v) used[v] = floor[v] + pi[v];
    double value = spanning_tree(g, used, degree, &parents);
    for (int v = 0; v < n + agents; ++v) value -= 2 * used[v];
    if (k == 0) step = 0.2 * std::max(0.0, value) / std::max(1, n);
    if (k == 0 || value > best + 1e-12 * std::abs(best)) {
      best = value;
      since_improved = 0;
    } else if (++since_improved >= kPatience) {
      step /= 2;
      since_improved = 0;
    }
    if (k == iterations) break;
    // Subgradients: the degrees' excess over 2; per point, the ends choosing each bin less
    // those choosing its opposite.
    for (int v = 0; v < n + agents; ++v) pi[v] = std::max(0.0, pi[v] + step * (degree[v] - 2));
    grad.assign(lambda.size(), 0.0);
    auto count = [&](int j, int v) {
      int b = lowest_bin[j];
      for (int e = 0; e < near; ++e) {
        if (neighbours[static_cast<std::size_t>(j) * near + e] == v) b = choice[static_cast<std::size_t>(j) * near + e];
      }
      if (b < half) grad[static_cast<std::size_t>(j) * half + b] += 1;
      else grad[static_cast<std::size_t>(j) * half + b - half] -= 1;
    };
    for (int v = 0; v < n; ++v) {
      const int p = parents[v];
      if (p < 0) continue;
      if (point_index[v] >= 0) count(point_index[v], p);
      if (p < n && point_index[p] >= 0) count(point_index[p], v);
    }
    // (A fifth of the penalties' step: after 300 steps at 100 x 10 / 1,000 x 100, 0.1 of
    // it gives 0.1 % / 0.3 % less, 0.5 0.3 % less / the same, 1 0.7 % / 0.1 % less.)
    for (std::size_t i = 0; i < lambda.size(); ++i) lambda[i] += 0.2 * step * grad[i];
  }
  return best;
}

double straight_length(const sim::Route& route) {
  double length = 0;
  for (std::size_t i = 1; i < route.waypoints.size(); ++i) {
    length += (route.waypoints[i].position - route.waypoints[i - 1].position).norm();
  }
  return length;
}

// The ways a travel task other than a visit point can be flown (sim::task_route): a
// line's one route, a sweep's four (its points as a line when it has no lanes).
std::vector<sim::Route> ways(const sim::TaskGeometry& task) {
  if (task.kind == ir::PrimitiveKind::SweepArea) {
    std::vector<sim::Route> routes = sim::sweep_routes(task);
    if (!routes.empty()) return routes;
  }
  return {sim::task_route(task, sim::Pose{}, 1)};  // a line's route needs no pose or radius
}

}  // namespace

double LowerBoundParts::makespan() const {
  return std::max({nearest_visit, total_work, spanning_tree, path_forest, turning_forest});
}

LowerBoundParts makespan_lower_bound_parts(const Problem& problem,
                                           const LowerBoundOptions& options) {
  LowerBoundParts parts;
  if (problem.agents.empty()) return parts;
  const int agents = static_cast<int>(problem.agents.size());
  double speeds = 0;
  for (const Agent& a : problem.agents) speeds += a.speed;
  auto dubins = [&](const Agent& agent) { return options.turns && agent.turn_radius > 0; };
  std::vector<sim::PreparedPose> starts;
  for (const Agent& a : problem.agents) starts.emplace_back(a.pose);

  // Each node's first leg from each start (metres; computed per task below, stored per
  // node), each task's soonest completion (seconds), the total work (metres).
  Graph g;
  std::vector<std::vector<double>> first_leg;  // [node][agent]
  double soonest_latest = 0;
  double work = 0;
  for (const Task& task : problem.tasks) {
    const sim::TaskGeometry& t = task.geometry;
    if (t.points.empty() || never_ends(t.kind)) continue;
    std::vector<sim::Route> flown;
    if (t.kind != ir::PrimitiveKind::VisitPoint) flown = ways(t);
    if (flown.empty() || flown.front().waypoints.size() < 2) {
      // A visit point, or a one-point line (flown to its point with a fixed heading: the
      // free-heading path is never longer). No execution.
      const sim::Vec2 p = t.points.front();
      std::vector<double> legs(agents);
      double soonest = kInfinity;
      for (int a = 0; a < agents; ++a) {
        const Agent& agent = problem.agents[a];
        legs[a] = dubins(agent) ? sim::dubins_to_point(starts[a], p, agent.turn_radius).length
                                : (p - agent.pose.position).norm();
        soonest = std::min(soonest, legs[a] / agent.speed);
      }
      g.add(p, Role::Point);
      first_leg.push_back(std::move(legs));
      soonest_latest = std::max(soonest_latest, soonest);
      continue;
    }
    // Where it can be entered and left, and its execution per agent (metres).
    std::vector<sim::Vec2> entries, exits;
    std::vector<sim::Pose> entry_poses, exit_poses;
    for (const sim::Route& r : flown) {
      entries.push_back(r.waypoints.front().position);
      exits.push_back(r.waypoints.back().position);
      entry_poses.push_back(r.waypoints.front());
      exit_poses.push_back(r.waypoints.back());
    }
    std::vector<double> entry_leg(agents, kInfinity), execution(agents, kInfinity);
    double soonest = kInfinity;
    if (options.turns) {
      // Per agent: the least over the ways of the path to the way's entry pose plus its
      // route; the executions depend only on the turn radius, so agents that share one
      // share them (computed once per radius).
      std::vector<std::pair<double, std::vector<double>>> by_radius;
      for (int a = 0; a < agents; ++a) {
        const Agent& agent = problem.agents[a];
        if (!dubins(agent)) {
          // A vehicle without a turn radius flies straight lines at least.
          double least_exec = kInfinity;
          for (const sim::Route& r : flown) least_exec = std::min(least_exec, straight_length(r));
          for (const sim::Vec2& e : entries) {
            entry_leg[a] = std::min(entry_leg[a], (e - agent.pose.position).norm());
          }
          execution[a] = least_exec;
          soonest = std::min(soonest, (entry_leg[a] + least_exec) / agent.speed);
          continue;
        }
        auto known = std::find_if(by_radius.begin(), by_radius.end(),
                                  [&](const auto& e) { return e.first == agent.turn_radius; });
        if (known == by_radius.end()) {
          std::vector<double> lengths;
          for (const sim::Route& r : flown) lengths.push_back(sim::route_length(r, agent.turn_radius));
          by_radius.emplace_back(agent.turn_radius, std::move(lengths));
          known = by_radius.end() - 1;
        }
        double complete = kInfinity;
        for (std::size_t w = 0; w < flown.size(); ++w) {
          const double approach = sim::dubins_length(
              starts[a], sim::PreparedPose(flown[w].waypoints.front()), agent.turn_radius);
          entry_leg[a] = std::min(entry_leg[a], approach);
          execution[a] = std::min(execution[a], known->second[w]);
          complete = std::min(complete, approach + known->second[w]);
        }
        soonest = std::min(soonest, complete / agent.speed);
      }
    } else {
      // Straight lines: a Dubins flight of a way is at least its straight length; the
      // point-mass model flies a line's polyline (the same) and a sweep as its area over
      // the lane width, entering and leaving it at its first vertex.
      double least_exec = kInfinity;
      for (const sim::Route& r : flown) least_exec = std::min(least_exec, straight_length(r));
      if (t.kind == ir::PrimitiveKind::SweepArea) {
        const double width = sim::sweep_width(t);
        least_exec = std::min(least_exec, width > 0 ? sim::polygon_area(t.points) / width : 0.0);
        entries.push_back(t.points.front());
        exits.push_back(t.points.front());
      }
      for (int a = 0; a < agents; ++a) {
        const Agent& agent = problem.agents[a];
        for (const sim::Vec2& e : entries) {
          entry_leg[a] = std::min(entry_leg[a], (e - agent.pose.position).norm());
        }
        execution[a] = least_exec;
        soonest = std::min(soonest, (entry_leg[a] + least_exec) / agent.speed);
      }
    }
    soonest_latest = std::max(soonest_latest, soonest);
    work += *std::min_element(execution.begin(), execution.end());
    const int entry = g.add(entries.front(), Role::Entry, {entries.begin() + 1, entries.end()});
    first_leg.push_back(std::move(entry_leg));
    const int exit = g.add(exits.front(), Role::Exit, {exits.begin() + 1, exits.end()});
    first_leg.emplace_back(agents, kInfinity);  // no route starts at an exit
    g.twin[entry] = exit;
    g.twin[exit] = entry;
    if (options.turns) {
      g.poses[entry] = std::move(entry_poses);
      g.poses[exit] = std::move(exit_poses);
    }
  }
  if (g.size() == 0) return parts;
  const int n = g.size();
  g.starts = agents;
  g.first_leg.resize(static_cast<std::size_t>(agents) * n);
  for (int v = 0; v < n; ++v) {
    for (int a = 0; a < agents; ++a) g.first_leg[static_cast<std::size_t>(a) * n + v] = first_leg[v][a];
  }
  parts.nearest_visit = soonest_latest;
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
  const bool points = std::any_of(g.role.begin(), g.role.end(), [](Role r) { return r == Role::Point; });
  if (options.turns && least_radius > 0 && options.turn_headings > 0 && points &&
      n <= options.turning_forest_max_nodes) {
    parts.turning_forest = (turning_forest(std::move(g), problem, least_radius, options) + work) / speeds;
  }
  // A margin for rounding: a bound must never exceed what it bounds.
  constexpr double kMargin = 1 - 1e-9;
  parts.nearest_visit *= kMargin;
  parts.total_work *= kMargin;
  parts.spanning_tree *= kMargin;
  parts.path_forest *= kMargin;
  parts.turning_forest *= kMargin;
  return parts;
}

namespace {

double polyline_length(const std::vector<sim::Vec2>& points) {
  double length = 0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

// The distance from p to the filled polygon (0 inside, by the even-odd rule).
double distance_to_polygon(const sim::Vec2& p, const std::vector<sim::Vec2>& polygon) {
  bool inside = false;
  double least = kInfinity;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const sim::Vec2& a = polygon[j];
    const sim::Vec2& b = polygon[i];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
      inside = !inside;
    }
    const sim::Vec2 ab = b - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0;
    least = std::min(least, (p - (a + t * ab)).norm());
  }
  return inside ? 0 : least;
}

}  // namespace

double travel_cost_lower_bound(const sim::Pose& from, const sim::TaskGeometry& task,
                               double turn_radius) {
  if (task.points.empty()) return 0;
  const double width = sim::sweep_width(task);
  const bool lanes = task.kind == ir::PrimitiveKind::SweepArea && task.points.size() >= 3 && width > 0;
  if (task.kind == ir::PrimitiveKind::VisitLine ||
      (task.kind == ir::PrimitiveKind::SweepArea && !lanes)) {
    // Flown as the line of its points (sim::task_route).
    return ((task.points.front() - from.position).norm() + polyline_length(task.points)) * (1 - 1e-9);
  }
  if (!lanes) return 0;
  // The strips as sim::sweep_passes cuts them: across the longest edge, ceil(extent / width)
  // of them (at most the lane limit), each crossed by the polygon, which is connected.
  const sim::Vec2 along = sim::lane_direction(task.points);
  const sim::Vec2 across(-along.y(), along.x());
  double low = kInfinity, high = -kInfinity;
  for (const sim::Vec2& v : task.points) {
    low = std::min(low, across.dot(v));
    high = std::max(high, across.dot(v));
  }
  const double extent = high - low;
  const double wanted = std::max(1.0, std::ceil(extent / width - 1e-9));
  const double passes =
      std::min(wanted, static_cast<double>(ir::PrimitiveLimits{}.max_sweep_lanes));
  const double spacing = extent / passes;
  const double approach = std::max(0.0, distance_to_polygon(from.position, task.points) - spacing / 2);
  const double lanes_length = spacing > 0 ? sim::polygon_area(task.points) / spacing : 0;
  const double turns = (passes - 1) * std::numbers::pi * std::max(0.0, turn_radius);
  return (approach + lanes_length + turns) * (1 - 1e-9);
}

TravelTaskEnds travel_task_ends(const sim::TaskGeometry& task) {
  TravelTaskEnds ends;
  if (task.points.empty() || never_ends(task.kind)) return ends;
  if (task.kind == ir::PrimitiveKind::VisitPoint) {
    ends.entries = ends.exits = {task.points.front()};
    return ends;
  }
  ends.execution = kInfinity;
  for (const sim::Route& r : ways(task)) {
    ends.entries.push_back(r.waypoints.front().position);
    ends.exits.push_back(r.waypoints.back().position);
    ends.execution = std::min(ends.execution, straight_length(r));
  }
  if (task.kind == ir::PrimitiveKind::SweepArea) {
    const double width = sim::sweep_width(task);
    ends.execution = std::min(ends.execution, width > 0 ? sim::polygon_area(task.points) / width : 0.0);
    ends.entries.push_back(task.points.front());
    ends.exits.push_back(task.points.front());
  }
  ends.execution *= 1 - 1e-9;
  return ends;
}

double makespan_lower_bound(const Problem& problem, const LowerBoundOptions& options) {
  return makespan_lower_bound_parts(problem, options).makespan();
}

}  // namespace csl::ccs
