#pragma once
// The guidance law: pure pursuit of a lookahead point on the planned path, giving the
// turn-rate command of the paper's autopilot interface.
//
// The vehicle aims at the point `lookahead` metres (of path) ahead of its projection
// on the path. The arc through the vehicle, tangent to its heading, that reaches that
// point has curvature 2 sin(eta) / D (eta: the angle between the heading and the line
// of sight, D: the distance); the command is speed times that curvature, clamped to the
// vehicle's turn limit. On a circle of radius R >= turn radius the law reproduces the
// circle exactly, so the planned Dubins arcs are flown as planned, and on a straight it
// converges to the line.
#include "sim/fleet/kinematics.h"
#include "sim/geometry/pose.h"

namespace csl::sim {

// The lookahead distance: 0.3 turn radii, at least 4 integration steps of flight.
// Short enough that turns start only ~0.15 r early (lanes are flown to their ends),
// long enough to stay stable at the integration step.
double default_lookahead(const VehicleParams& params);

// Turn rate (rad/s, positive counter-clockwise) towards `target`, clamped.
double pursuit_turn_rate(const Pose& pose, const Vec2& target, const VehicleParams& params);

}  // namespace csl::sim
