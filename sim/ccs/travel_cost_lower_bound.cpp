#include "sim/ccs/lower_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/geometry/route.h"
#include "sim/geometry/sweep_lanes.h"

namespace csl::ccs {
namespace {

// The distance from p to the filled polygon (0 inside, by the even-odd rule).
double distance_to_polygon(const sim::Vec2& p, const std::vector<sim::Vec2>& polygon) {
  bool inside = false;
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const sim::Vec2& a = polygon[j];
    const sim::Vec2& b = polygon[i];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
      inside = !inside;
    }
    const sim::Vec2 ab = b - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0;
    least = std::min(least, (p - (a + t * ab)).norm());
  }
  return inside ? 0 : least;
}

}  // namespace

double travel_cost_lower_bound(const sim::Pose& from, const sim::TaskGeometry& task,
                               double turn_radius) {
  if (task.points.empty()) return 0;
  const double width = sim::sweep_width(task);
  const bool lanes = task.kind == ir::PrimitiveKind::SweepArea && task.points.size() >= 3 && width > 0;
  if (task.kind == ir::PrimitiveKind::VisitLine ||
      (task.kind == ir::PrimitiveKind::SweepArea && !lanes)) {
    // Flown as the line of its points (sim::task_route).
    return ((task.points.front() - from.position).norm() + sim::polyline_length(task.points)) * (1 - 1e-9);
  }
  if (!lanes) return 0;
  // The strips as sim::sweep_passes cuts them: across the longest edge, ceil(extent / width)
  // of them (at most the lane limit), each crossed by the polygon, which is connected.
  const sim::Vec2 along = sim::lane_direction(task.points);
  const sim::Vec2 across(-along.y(), along.x());
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (const sim::Vec2& v : task.points) {
    low = std::min(low, across.dot(v));
    high = std::max(high, across.dot(v));
  }
  const double extent = high - low;
  const double wanted = std::max(1.0, std::ceil(extent / width - 1e-9));
  const double passes =
      std::min(wanted, static_cast<double>(ir::PrimitiveLimits{}.max_sweep_lanes));
  const double spacing = extent / passes;
  const double approach = std::max(0.0, distance_to_polygon(from.position, task.points) - spacing / 2);
  const double lanes_length = spacing > 0 ? sim::polygon_area(task.points) / spacing : 0;
  const double turns = (passes - 1) * std::numbers::pi * std::max(0.0, turn_radius);
  return (approach + lanes_length + turns) * (1 - 1e-9);
}

}  // namespace csl::ccs
