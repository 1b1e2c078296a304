#include "sim/geometry/primitive_geometry.h"

namespace csl::sim {

TaskGeometry task_geometry(const ast::Primitive& primitive, const LocalFrame& frame) {
  TaskGeometry geometry;
  geometry.kind = primitive.kind();
  geometry.radius = primitive.radius;
  geometry.width = primitive.width;
  geometry.points.reserve(primitive.points.size());
  for (const ast::Point& p : primitive.points) geometry.points.push_back(frame.to_local(p.lat, p.lon));
  return geometry;
}

}  // namespace csl::sim
