#include "sim/ccs/lower_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sim/geometry/dubins.h"

namespace csl::ccs {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The graph of the tree bounds: points 0..n-1 and the root n (every start merged).
struct Graph {
  std::vector<sim::Vec2> points;
  std::vector<double> to_root;  // metres of each point's cheapest first leg
  int size() const { return static_cast<int>(points.size()); }
};

// A minimum spanning tree of the root and the points under the costs
// c(u, v) + pi[u] + pi[v] (pi[n] is the root's), by Prim's algorithm from the root,
// O(n^2). Returns the tree's cost; degree[v] = v's edges in it.
double spanning_tree(const Graph& g, const std::vector<double>& pi, std::vector<int>& degree) {
  const int n = g.size();
  degree.assign(n + 1, 0);
  std::vector<double> best(n);
  std::vector<int> parent(n, n);
  std::vector<bool> in_tree(n, false);
  for (int i = 0; i < n; ++i) best[i] = g.to_root[i] + pi[i] + pi[n];
  double tree = 0;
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
// (the penalties start at 0, and the best value is kept).
double path_forest(const Graph& g, int agents, int iterations, double plain_tree,
                   const std::vector<int>& plain_degree) {
  const int n = g.size();
  std::vector<double> pi(n + 1, 0.0);
  std::vector<int> degree = plain_degree;
  double best = plain_tree;
  double value = plain_tree;
  // Step sizes: a fraction of the mean edge, halved whenever the bound has not improved
  // for a while (the classic Held-Karp schedule); penalties stay >= 0 (inequalities).
  // (0.2 of the mean edge and a patience of 10 reach the best value on the benchmark's
  // instances within 0.1 % of what 1,000 iterations reach; tried 0.01-1 and 5-20.)
  double step = 0.2 * plain_tree / std::max(1, n);
  constexpr int kPatience = 10;
  int since_improved = 0;
  for (int k = 0; k < iterations; ++k) {
    // Complementary slackness: every limit holds, and every penalised one with equality.
    bool tight = true;
    for (int i = 0; i <= n; ++i) {
      const int target = i == n ? agents : 2;
      tight = tight && degree[i] <= target && (pi[i] == 0 || degree[i] == target);
    }
    if (tight) break;  // the tree is an optimal forest of paths: nothing more to gain
    for (int i = 0; i <= n; ++i) {
      const int target = i == n ? agents : 2;
      pi[i] = std::max(0.0, pi[i] + step * (degree[i] - target));
    }
    value = spanning_tree(g, pi, degree);
    double penalties = 0;
    for (int i = 0; i < n; ++i) penalties += 2 * pi[i];
    penalties += agents * pi[n];
    value -= penalties;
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
  // Each point's shortest first leg (metres) and soonest visit (seconds) over the agents.
  std::vector<sim::PreparedPose> starts;
  for (const Agent& a : problem.agents) starts.emplace_back(a.pose);
  g.to_root.assign(g.points.size(), kInfinity);
  for (std::size_t i = 0; i < g.points.size(); ++i) {
    double soonest = kInfinity;
    for (std::size_t a = 0; a < starts.size(); ++a) {
      const Agent& agent = problem.agents[a];
      const double d =
          options.turns && agent.turn_radius > 0
              ? sim::dubins_to_point(starts[a], g.points[i], agent.turn_radius).length
              : (g.points[i] - agent.pose.position).norm();
      g.to_root[i] = std::min(g.to_root[i], d);
      soonest = std::min(soonest, d / agent.speed);
    }
    parts.nearest_visit = std::max(parts.nearest_visit, soonest);
  }
  std::vector<int> degree;
  const std::vector<double> no_penalty(g.points.size() + 1, 0.0);
  const double tree = spanning_tree(g, no_penalty, degree);
  parts.spanning_tree = tree / speeds;
  if (options.forest_iterations > 0) {
    const int agents = static_cast<int>(problem.agents.size());
    parts.path_forest = path_forest(g, agents, options.forest_iterations, tree, degree) / speeds;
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
