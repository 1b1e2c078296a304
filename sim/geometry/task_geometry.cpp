#include "sim/geometry/task_geometry.h"

#include "sim/geometry/dubins.h"
#include "sim/geometry/route.h"

namespace csl::sim {

TaskCost task_cost(const TaskGeometry& task, const Pose& from, double turn_radius) {
  TaskCost cost;
  cost.end = from;
  if (task.points.empty()) return cost;
  switch (task.kind) {
    case ir::PrimitiveKind::VisitPoint: {
      const PointPath path = dubins_to_point(from, task.points.front(), turn_radius);
      cost.approach = path.length;
      cost.end = path.end;
      return cost;
    }
    case ir::PrimitiveKind::LoiterPoint: {
      const LoiterEntry entry = loiter_entry(task.points.front(), loiter_radius(task, turn_radius),
                                             from, turn_radius);
      cost.approach = entry.approach.length();
      cost.end = entry.approach.sample(cost.approach);
      return cost;
    }
    case ir::PrimitiveKind::VisitLine:
    case ir::PrimitiveKind::SweepArea:
    case ir::PrimitiveKind::PatrolLine:
    case ir::PrimitiveKind::PatrolArea: {
      const Route route = task_route(task, from, turn_radius);
      cost.approach = dubins_length(from, route.waypoints.front(), turn_radius);
      if (route.cyclic) {
        cost.end = route.waypoints.front();  // track tasks never end: where they start
      } else {
        cost.execution = route_length(route, turn_radius);
        cost.end = route.waypoints.back();
      }
      return cost;
    }
  }
  return cost;
}

}  // namespace csl::sim
