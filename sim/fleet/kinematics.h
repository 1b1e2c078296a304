#pragma once
// The vehicle model: a fixed-wing UAV at constant speed whose only control is its turn
// rate, limited by the minimum turn radius (|turn rate| <= speed / turn_radius). This
// is the interface the paper's Piccolo autopilot offers the mid-level controllers
// (section V: "a waypoint and turn-rate interface").
#include "sim/geometry/pose.h"

namespace csl::sim {

// The fixed integration step of the simulation, in seconds. Vehicle::step splits any dt
// into steps of at most this length; over one step the turn rate is held constant and
// the motion integrated exactly (an arc of a circle).
inline constexpr double kIntegrationStep = 0.1;

// Defaults: a small fixed-wing UAV like the paper's Sig Rascal 110 (6 ft wingspan,
// about an hour of flight): 20 m/s, 100 m minimum turn radius (a bank of ~22 degrees),
// 100 m above the frame origin, and a battery that lasts one hour (level in percent).
struct VehicleParams {
  double speed = 20;                            // m/s
  double turn_radius = 100;                     // m
  double altitude = 100;                        // m
  double battery_drain_per_second = 100.0 / 3600;  // percent of a full battery per second
  double track_sample_period = 1.0;             // s between recorded track points; 0: off
  [[nodiscard]] double max_turn_rate() const { return speed / turn_radius; }
};

// The turn rate clamped to the vehicle's limit.
double clamp_turn_rate(double turn_rate, const VehicleParams& params);

// The pose after flying `dt` seconds at `speed` with constant `turn_rate` (rad/s,
// positive counter-clockwise): an exact arc, or a straight line when the rate is 0.
Pose integrate_pose(const Pose& pose, double speed, double turn_rate, double dt);

}  // namespace csl::sim
