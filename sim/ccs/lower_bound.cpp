#include "sim/ccs/lower_bound.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace csl::ccs {

double makespan_lower_bound(const Problem& problem) {
  if (problem.agents.empty()) return 0;
  std::vector<sim::Vec2> points;
  for (const Task& t : problem.tasks) {
    if (t.geometry.kind == ir::PrimitiveKind::VisitPoint && !t.geometry.points.empty()) {
      points.push_back(t.geometry.points.front());
    }
  }
  double speeds = 0;
  for (const Agent& a : problem.agents) speeds += a.speed;
  // Nearest start per point (metres), and the longest nearest-agent visit (seconds).
  double longest_visit = 0;
  std::vector<double> to_root(points.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < points.size(); ++i) {
    double soonest = std::numeric_limits<double>::infinity();
    for (const Agent& a : problem.agents) {
      const double d = (points[i] - a.pose.position).norm();
      to_root[i] = std::min(to_root[i], d);
      soonest = std::min(soonest, d / a.speed);
    }
    longest_visit = std::max(longest_visit, soonest);
  }
  // Prim's algorithm from the root: `best[i]` is point i's cheapest edge to the tree.
  std::vector<double> best = to_root;
  std::vector<bool> in_tree(points.size(), false);
  double tree = 0;
  for (std::size_t added = 0; added < points.size(); ++added) {
    std::size_t next = 0;
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!in_tree[i] && best[i] < least) {
        least = best[i];
        next = i;
      }
    }
    in_tree[next] = true;
    tree += least;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!in_tree[i]) best[i] = std::min(best[i], (points[i] - points[next]).norm());
    }
  }
  return std::max(longest_visit, tree / speeds) * (1 - 1e-9);
}

}  // namespace csl::ccs
