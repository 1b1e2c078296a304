#include "sim/ccs/dubins_cost_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/ccs/lower_bound.h"
#include "sim/geometry/dubins.h"

namespace csl::ccs {

StepCost DubinsCostModel::append(const Agent& agent, const sim::Pose& from,
                                 const sim::TaskGeometry& task) const {
  const sim::TaskCost c = sim::task_cost(task, from, agent.turn_radius);
  return StepCost{c.total(), c.end};
}

double DubinsCostModel::lower_bound(const Agent& agent, const sim::Pose& from,
                                    const sim::TaskGeometry& task) const {
  if (task.kind == ir::PrimitiveKind::VisitPoint) {
    return task.points.empty() ? 0 : (task.points.front() - from.position).norm() * (1 - 1e-9);
  }
  if (task.kind == ir::PrimitiveKind::VisitLine || task.kind == ir::PrimitiveKind::SweepArea) {
    return travel_cost_lower_bound(from, task, agent.turn_radius);
  }
  return 0;
}

StepCost HeadingGridDubinsCostModel::append(const Agent& agent, const sim::Pose& from,
                                            const sim::TaskGeometry& task) const {
  if (task.kind != ir::PrimitiveKind::VisitPoint || task.points.empty()) {
    const sim::TaskCost c = sim::task_cost(task, from, agent.turn_radius);
    return StepCost{c.total(), c.end};
  }
  StepCost best{std::numeric_limits<double>::infinity(), {}};
  const sim::PreparedPose start(from);  // measured against every heading
  for (int k = 0; k < headings_; ++k) {
    const sim::Pose to{task.points.front(), 2 * M_PI * k / headings_};
    const double length = sim::dubins_length(start, sim::PreparedPose(to), agent.turn_radius);
    if (length < best.cost) best = StepCost{length, to};
  }
  return best;
}

}  // namespace csl::ccs
