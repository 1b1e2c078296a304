#pragma once
// A mission's primitive (lat/lon, as written) as a TaskGeometry in the local frame.
#include "ir/ast.h"
#include "sim/geometry/local_frame.h"
#include "sim/geometry/task_geometry.h"

namespace csl::sim {

TaskGeometry task_geometry(const ast::Primitive& primitive, const LocalFrame& frame);

// Whether two primitives fly the same (behaviour, dimension, radius, width, points; not
// their locations in a file): a changed one is a mission update.
[[nodiscard]] bool same_flight(const ast::Primitive& a, const ast::Primitive& b);

}  // namespace csl::sim
