#include "sim/ccs/exact.h"

#include "sim/ccs/cost_model.h"
#include "sim/ccs/route_dp.h"

namespace csl::ccs {

std::optional<Allocation> exact_point_mass(const Problem& problem) {
  const int n = static_cast<int>(problem.tasks.size());
  if (n > kExactMaxTasks) return std::nullopt;
  for (const Task& t : problem.tasks) {
    if (never_ends(t.geometry.kind)) return std::nullopt;
  }
  const PointMassCostModel model;
  std::vector<detail::SubsetRoutes> routes;
  std::vector<double> speeds;
  for (const Agent& agent : problem.agents) {
    detail::RouteCosts c;
    c.tasks = n;
    c.start.resize(n);
    c.leg.resize(static_cast<std::size_t>(n) * n);
    std::vector<sim::Pose> ends(n);
    for (int j = 0; j < n; ++j) {
      const StepCost s = model.append(agent, agent.pose, problem.tasks[j].geometry);
      c.start[j] = s.cost;
      ends[j] = s.end;
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        c.leg[static_cast<std::size_t>(i) * n + j] =
            model.append(agent, ends[i], problem.tasks[j].geometry).cost;
      }
    }
    c.start_final = c.start;
    c.leg_final = c.leg;
    routes.emplace_back(c);
    speeds.push_back(agent.speed);
  }
  const std::vector<unsigned> subsets = detail::best_partition(routes, speeds, n);
  TaskOrders orders(problem.agents.size());
  for (std::size_t a = 0; a < subsets.size(); ++a) {
    for (const auto& [task, state] : routes[a].route(subsets[a])) orders[a].push_back(task);
  }
  return cost_orders(problem, model, orders);
}

}  // namespace csl::ccs
