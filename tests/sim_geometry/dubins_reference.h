#pragma once
// An independent Dubins solver for the tests: tangent lines between turning circles
// (CSC) and a third circle touching both (CCC), built geometrically rather than from
// the closed-form word formulas the library uses.
#include "sim/geometry/pose.h"

namespace csl::sim::testing {

double reference_dubins_length(const Pose& from, const Pose& to, double radius);

}  // namespace csl::sim::testing
