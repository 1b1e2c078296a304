#include "sim/ccs/local_search_prepared_model.h"

#include <algorithm>
#include <limits>

#include "sim/ccs/dubins_cost_model.h"
#include "sim/geometry/dubins.h"

namespace csl::ccs {

PreparedTravelModel::PreparedTravelModel(const Problem& problem, const CostModel& base)
    : base_(base) {
  if (dynamic_cast<const DubinsCostModel*>(&base) == nullptr) return;
  std::vector<double> radii;
  for (const Agent& a : problem.agents) {
    if (std::find(radii.begin(), radii.end(), a.turn_radius) == radii.end()) {
      radii.push_back(a.turn_radius);
    }
  }
  for (const Task& t : problem.tasks) {
    const sim::TaskGeometry& g = t.geometry;
    if (g.points.empty() || (g.kind != ir::PrimitiveKind::VisitLine &&
                             g.kind != ir::PrimitiveKind::SweepArea)) {
      continue;
    }
    Prepared p;
    if (g.kind == ir::PrimitiveKind::SweepArea) p.ways = sim::sweep_routes(g);
    // A line, or a sweep without lanes: the route of its points (needs no pose or radius).
    if (p.ways.empty()) p.ways.push_back(sim::task_route(g, sim::Pose{}, 1));
    for (const double r : radii) {
      std::vector<double> lengths;
      for (const sim::Route& way : p.ways) lengths.push_back(sim::route_length(way, r));
      p.executions.emplace_back(r, std::move(lengths));
    }
    prepared_.emplace(&g, std::move(p));
  }
}

StepCost PreparedTravelModel::append(const Agent& agent, const sim::Pose& from,
                                     const sim::TaskGeometry& task) const {
  if (task.kind != ir::PrimitiveKind::VisitLine && task.kind != ir::PrimitiveKind::SweepArea) {
    return base_.append(agent, from, task);
  }
  const auto it = prepared_.find(&task);
  if (it == prepared_.end()) return base_.append(agent, from, task);
  const Prepared& p = it->second;
  const std::vector<double>* executions = nullptr;
  for (const auto& [radius, lengths] : p.executions) {
    if (radius == agent.turn_radius) executions = &lengths;
  }
  if (executions == nullptr) return base_.append(agent, from, task);
  // As sim::task_route chooses (the least approach + execution, the first of equals) and
  // sim::task_cost prices (that approach plus that execution).
  std::size_t best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.ways.size(); ++i) {
    const double cost =
        sim::dubins_length(from, p.ways[i].waypoints.front(), agent.turn_radius) + (*executions)[i];
    if (cost < best_cost) {
      best_cost = cost;
      best = i;
    }
  }
  return StepCost{best_cost, p.ways[best].waypoints.back()};
}

}  // namespace csl::ccs
