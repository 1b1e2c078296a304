#pragma once
// Well-formedness of one TRAVEL/TRACK primitive (docs/SEMANTICS.md sections 1 and 2):
// point counts per dimension, LAT/LON ranges, REFERENCE, positive RADIUS/WIDTH, and
// simple polygons for 2-D primitives (no repeated consecutive points, no three
// consecutive collinear points, non-zero area, no crossing edges). Coordinates are
// treated as planar (lon, lat) for the polygon tests.
#include <string_view>

#include "ir/ast.h"
#include "support/diagnostics.h"

namespace csl::ir {

// Lane spacing of a sweep whose primitive gives no WIDTH, metres: the ground footprint of
// a small UAV's downward camera at ~100 m altitude (used by the checker and the fleet).
inline constexpr double kDefaultSweepWidth = 100.0;

struct PrimitiveLimits {
  // The most lanes a sweep area may be flown in: its extent across its longest edge
  // over WIDTH (rounded up). 1,000 lanes cover a 10 km wide area at 10 m or 50 km at
  // 50 m, more than a mission flies; pricing such a sweep takes ~3 ms (docs/FLEET.md).
  // An area of degrees at a width of metres (millions of lanes, gigabytes of route in
  // the Publisher's cycle) is refused. The fleet never expands a sweep past it either.
  std::size_t max_sweep_lanes = 1'000;
};

// The lanes a sweep area's primitive is flown in, by the simulator's rule (extent across
// the longest edge / WIDTH, rounded up) in metres of a local equirectangular projection
// at the first point (within a fraction of a percent of the fleet's local frame over
// the areas a mission sweeps). 0 for primitives that are not sweep areas.
double sweep_lane_count(const ast::Primitive& primitive);

// owner: the mission id, for messages, which use the words of `syntax`. Reports every
// problem; true if none.
bool check_primitive(const ast::Primitive& primitive, std::string_view owner,
                     Diagnostics& diagnostics, ast::Syntax syntax = ast::Syntax::Xml,
                     const PrimitiveLimits& limits = {});

}  // namespace csl::ir
