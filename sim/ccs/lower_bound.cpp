#include "sim/ccs/lower_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sim/geometry/dubins.h"

namespace csl::ccs {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The graph of the tree bounds: points 0..n-1, the agents' starts n..n+A-1, and a root
// joined to every start at cost 0 (so the starts are one root, as in lower_bound.h, but
// each keeps its own degree: one route, so at most one edge to a point).
struct Graph {
  std::vector<sim::Vec2> points;
  int starts = 0;
  std::vector<double> first_leg;  // [a * n + i]: metres of start a's first leg to point i
  [[nodiscard]] int size() const { return static_cast<int>(points.size()); }
};

// A minimum spanning tree of the root, the starts and the points under the costs
// c(u, v) + pi[u] + pi[v] (pi: points, then starts; the root's is 0), by Prim's algorithm
// from the root, O(n (n + A)). Every start hangs from the root (its edge there, pi[start],
// is never dearer than one through a point). Returns the tree's cost; degree[v] = v's
// edges in it.
double spanning_tree(const Graph& g, const std::vector<double>& pi, std::vector<int>& degree) {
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
  for (int added = 0; added < n; ++added) {
    int next = -1;
    double least = kInfinity;
    for (int i = 0; i < n; ++i) {
      if (!in_tree[i] && best[i] < least) {
        least = best[i];
        next = i;
      }
    }
    in_tree[next] = true;
    tree += least;
    ++degree[next];
    ++degree[parent[next]];
    const sim::Vec2 at = g.points[next];
    const double pi_next = pi[next];
    for (int i = 0; i < n; ++i) {
      if (in_tree[i]) continue;
      const double c = (g.points[i] - at).norm() + pi_next + pi[i];
      if (c < best[i]) {
        best[i] = c;
        parent[i] = next;
      }
    }
  }
  return tree;
}

// The path forest's Lagrangian bound (lower_bound.h), metres; at least the plain tree
// (the penalties start at 0, and the best value is kept). Limits: 2 edges per point, 2 per
// start (the root's and one route).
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

}  // namespace

double LowerBoundParts::makespan() const {
  return std::max({nearest_visit, spanning_tree, path_forest});
}

LowerBoundParts makespan_lower_bound_parts(const Problem& problem,
                                           const LowerBoundOptions& options) {
  LowerBoundParts parts;
  if (problem.agents.empty()) return parts;
  Graph g;
  for (const Task& t : problem.tasks) {
    if (t.geometry.kind == ir::PrimitiveKind::VisitPoint && !t.geometry.points.empty()) {
      g.points.push_back(t.geometry.points.front());
    }
  }
  if (g.points.empty()) return parts;
  double speeds = 0;
  for (const Agent& a : problem.agents) speeds += a.speed;
  // Each start's first leg to each point (metres), and each point's soonest visit
  // (seconds) over the agents.
  const int n = g.size();
  g.starts = static_cast<int>(problem.agents.size());
  g.first_leg.resize(static_cast<std::size_t>(g.starts) * n);
  std::vector<double> soonest(n, kInfinity);
  for (int a = 0; a < g.starts; ++a) {
    const Agent& agent = problem.agents[a];
    const sim::PreparedPose start(agent.pose);
    for (int i = 0; i < n; ++i) {
      const double d = options.turns && agent.turn_radius > 0
                           ? sim::dubins_to_point(start, g.points[i], agent.turn_radius).length
                           : (g.points[i] - agent.pose.position).norm();
      g.first_leg[static_cast<std::size_t>(a) * n + i] = d;
      soonest[i] = std::min(soonest[i], d / agent.speed);
    }
  }
  parts.nearest_visit = *std::max_element(soonest.begin(), soonest.end());
  std::vector<int> degree;
  const std::vector<double> no_penalty(n + g.starts, 0.0);
  const double tree = spanning_tree(g, no_penalty, degree);
  parts.spanning_tree = tree / speeds;
  if (options.forest_iterations > 0) {
    parts.path_forest = path_forest(g, options.forest_iterations, tree, degree) / speeds;
  }
  // A margin for rounding: a bound must never exceed what it bounds.
  constexpr double kMargin = 1 - 1e-9;
  parts.nearest_visit *= kMargin;
  parts.spanning_tree *= kMargin;
  parts.path_forest *= kMargin;
  return parts;
}

double makespan_lower_bound(const Problem& problem, const LowerBoundOptions& options) {
  return makespan_lower_bound_parts(problem, options).makespan();
}

}  // namespace csl::ccs
