#include "sim/ccs/cost_model.h"

#include <cmath>

#include "sim/geometry/sweep_lanes.h"

namespace csl::ccs {
namespace {

double polyline_length(const std::vector<sim::Vec2>& points) {
  double length = 0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

}  // namespace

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
      execution = polyline_length(task.points);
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
