#include "sim/ccs/cost_model.h"

#include <cmath>

#include "sim/geometry/route.h"
#include "sim/geometry/sweep_lanes.h"

namespace csl::ccs {
StepCost PointMassCostModel::append(const Agent& /*agent*/, const sim::Pose& from,
                                    const sim::TaskGeometry& task) const {
  if (task.points.empty()) return StepCost{0, from};
  const sim::Vec2& first = task.points.front();
  double execution = 0;
  sim::Pose end{first, from.heading};
  switch (task.kind) {
    case ir::PrimitiveKind::VisitPoint:
    case ir::PrimitiveKind::LoiterPoint:
    case ir::PrimitiveKind::PatrolLine:
    case ir::PrimitiveKind::PatrolArea:
      break;
    case ir::PrimitiveKind::VisitLine:
      execution = sim::polyline_length(task.points);
      end.position = task.points.back();
      break;
    case ir::PrimitiveKind::SweepArea: {
      const double width = task.width.value_or(kDefaultSweepWidth);
      execution = width > 0 ? sim::polygon_area(task.points) / width : 0;
      break;
    }
  }
  const sim::Vec2 d = first - from.position;
  if (d.squaredNorm() > 0 && task.kind != ir::PrimitiveKind::VisitLine) {
    end.heading = std::atan2(d.y(), d.x());
    if (end.heading < 0) end.heading += 2 * M_PI;
  }
  return StepCost{d.norm() + execution, end};
}

}  // namespace csl::ccs
