#include "sim/ccs/construction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "sim/ccs/greedy.h"
#include "sim/ccs/local_search.h"

namespace csl::ccs {
namespace {

// A straight-line open route from `start` through `points[tasks]`: nearest neighbour, then
// 2-opt to a local optimum. Returns its metres; reorders `tasks`.
double straight_route(const sim::Vec2& start, const std::vector<sim::Vec2>& points,
                      std::vector<int>& tasks) {
  const int n = static_cast<int>(tasks.size());
  if (n == 0) return 0;
  sim::Vec2 at = start;
  for (int k = 0; k < n; ++k) {  // nearest neighbour, ties by position (deterministic)
    int best = k;
    double best_d = std::numeric_limits<double>::infinity();
    for (int m = k; m < n; ++m) {
      const double d = (points[tasks[m]] - at).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = m;
      }
    }
    std::swap(tasks[k], tasks[best]);
    at = points[tasks[k]];
  }
  auto point = [&](int k) { return k < 0 ? start : points[tasks[k]]; };
  auto d = [&](int i, int j) { return (point(i) - point(j)).norm(); };
  for (bool improved = true; improved;) {
    improved = false;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {  // reverse tasks[i..j]
        const double before = d(i - 1, i) + (j + 1 < n ? d(j, j + 1) : 0);
        const double after = d(i - 1, j) + (j + 1 < n ? d(i, j + 1) : 0);
        if (after < before - 1e-9) {
          std::reverse(tasks.begin() + i, tasks.begin() + j + 1);
          improved = true;
        }
      }
    }
  }
  double metres = 0;
  for (int k = 0; k < n; ++k) metres += d(k - 1, k);
  return metres;
}

// The turns of that route: the sum over its vertices (the start with its heading, then
// every point but the last) of the heading change, times the turn radius: a rough price
// of the loops a curvature-bounded vehicle flies where the straight route has corners.
double turn_metres(const sim::Pose& start, double radius, const std::vector<sim::Vec2>& points,
                   const std::vector<int>& tasks) {
  double heading = start.heading, turns = 0;
  sim::Vec2 at = start.position;
  for (int t : tasks) {
    const sim::Vec2 leg = points[t] - at;
    if (leg.squaredNorm() == 0) continue;
    const double next = std::atan2(leg.y(), leg.x());
    turns += std::abs(std::remainder(next - heading, 2 * M_PI));
    heading = next;
    at = points[t];
  }
  return turns * radius;
}

}  // namespace

std::optional<TaskOrders> partition_construct(const Problem& problem, const CostModel& model,
                                              const PartitionOptions& options,
                                              std::int64_t* evaluations) {
  const int agents = static_cast<int>(problem.agents.size());
  const int tasks = static_cast<int>(problem.tasks.size());
  if (agents == 0) return std::nullopt;
  std::vector<sim::Vec2> points;
  for (const Task& t : problem.tasks) {
    if (t.geometry.kind != ir::PrimitiveKind::VisitPoint || t.geometry.points.empty()) {
      return std::nullopt;
    }
    points.push_back(t.geometry.points.front());
  }
  double mean_speed = 0;
  for (const Agent& a : problem.agents) mean_speed += a.speed / agents;

  // 1. Partition: cells of a power diagram whose prices balance the estimated route times.
  std::vector<sim::Vec2> centre(agents);
  for (int a = 0; a < agents; ++a) centre[a] = problem.agents[a].pose.position;
  std::vector<double> price(agents, 0.0);
  TaskOrders cells(agents), best_cells;
  double best_makespan = std::numeric_limits<double>::infinity();
  std::vector<double> time(agents);
  double step = options.step;
  for (int round = 0; round < std::max(1, options.rounds); ++round) {
    for (std::vector<int>& c : cells) c.clear();
    for (int t = 0; t < tasks; ++t) {
      int best = 0;
      double best_value = std::numeric_limits<double>::infinity();
      for (int a = 0; a < agents; ++a) {
        const double value = (points[t] - centre[a]).norm() + price[a];
        if (value < best_value) {
          best_value = value;
          best = a;
        }
      }
      cells[best].push_back(t);
    }
    double makespan = 0, mean = 0;
    for (int a = 0; a < agents; ++a) {
      const Agent& agent = problem.agents[a];
      const double straight = straight_route(agent.pose.position, points, cells[a]);
      const double turns = turn_metres(agent.pose, agent.turn_radius, points, cells[a]);
      time[a] = (straight + options.turn_weight * turns) / agent.speed;
      makespan = std::max(makespan, time[a]);
      mean += time[a] / agents;
    }
    if (makespan < best_makespan) {
      best_makespan = makespan;
      best_cells = cells;
    }
    for (int a = 0; a < agents; ++a) {
      price[a] += step * (time[a] - mean) * mean_speed;
      sim::Vec2 sum = options.anchor_weight * problem.agents[a].pose.position;
      for (int t : cells[a]) sum += points[t];
      centre[a] = sum / (options.anchor_weight + static_cast<double>(cells[a].size()));
    }
    step *= options.step_decay;
  }

  // 2. Route: each cell searched on its own, costed by the model.
  TaskOrders orders(agents);
  LocalSearchOptions route;
  route.kicks = 0;  // kicks move steps between plans: one plan has none
  route.max_evaluations = options.route_evaluations;
  for (int a = 0; a < agents; ++a) {
    const std::vector<int>& cell = best_cells[a];
    if (cell.size() < 2) {
      orders[a] = cell;
      continue;
    }
    Problem one;
    one.agents = {problem.agents[a]};
    for (int t : cell) one.tasks.push_back(problem.tasks[t]);
    TaskOrders start(1);
    start[0].resize(cell.size());
    std::iota(start[0].begin(), start[0].end(), 0);
    // Two starts, the straight route's order and the model's own nearest neighbour (the
    // greedy on this one vehicle), each searched; the better is kept.
    Allocation best;
    std::vector<Allocation> froms{cost_orders(one, model, start), greedy_allocate(one, model)};
    for (const Allocation& from : froms) {
      LocalSearchStats stats;
      Allocation routed = improve_allocation(one, model, from, {}, route, &stats);
      if (evaluations) *evaluations += stats.evaluations + 2 * static_cast<std::int64_t>(cell.size());
      if (best.plans.empty() || better(objective(routed), objective(best))) best = std::move(routed);
    }
    for (const PlanStep& s : best.plans[0].steps) orders[a].push_back(cell[s.task]);
  }
  return orders;
}

}  // namespace csl::ccs
