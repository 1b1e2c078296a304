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

bool same_flight(const ast::Primitive& a, const ast::Primitive& b) {
  if (a.behavior != b.behavior || a.dimension != b.dimension || a.radius != b.radius ||
      a.width != b.width || a.points.size() != b.points.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    if (a.points[i].lat != b.points[i].lat || a.points[i].lon != b.points[i].lon ||
        a.points[i].alt != b.points[i].alt) {
      return false;
    }
  }
  return true;
}

}  // namespace csl::sim
