#pragma once
// Well-formedness of one TRAVEL/TRACK primitive (CSL-SEMANTICS.md sections 1 and 2):
// point counts per dimension, LAT/LON ranges, REFERENCE, positive RADIUS/WIDTH, and
// simple polygons for 2-D primitives (no repeated consecutive points, no three
// consecutive collinear points, non-zero area, no crossing edges). Coordinates are
// treated as planar (lon, lat) for the polygon tests.
#include <string_view>

#include "ir/ast.h"
#include "support/diagnostics.h"

namespace csl::ir {

// owner: the mission id, for messages, which use the words of `syntax`. Reports every
// problem; true if none.
bool check_primitive(const ast::Primitive& primitive, std::string_view owner,
                     Diagnostics& diagnostics, ast::Syntax syntax = ast::Syntax::Xml);

}  // namespace csl::ir
