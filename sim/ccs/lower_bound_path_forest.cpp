#include "sim/ccs/lower_bound_graph.h"

#include <algorithm>

// Why the path forest is a bound (lower_bound.cpp for the notation):
//   - path forest: that tree has at most 2 edges at every node but the root (a visit point:
//     in and out; an entry: in and its execution; an exit: its execution and out; a start:
//     the root's and the first leg), so its cost under c + pi(u) + pi(v) less 2 sum pi is
//     at most its cost under c for pi >= 0; the least spanning tree under c + pi is below
//     that.

namespace csl::ccs::lower_bound_internal {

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

}  // namespace csl::ccs::lower_bound_internal
