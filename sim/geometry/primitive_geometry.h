#pragma once
// A mission's primitive (lat/lon, as written) as a TaskGeometry in the local frame.
#include "ir/ast.h"
#include "sim/geometry/local_frame.h"
#include "sim/geometry/task_geometry.h"

namespace csl::sim {

TaskGeometry task_geometry(const ast::Primitive& primitive, const LocalFrame& frame);

}  // namespace csl::sim
