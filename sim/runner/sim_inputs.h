#pragma once
// What a simulator run is given besides the controller (docs/SIMULATOR.md): the fleet
// file, timed patches (--patch T:FILE) and scripted fleet events (--vehicle-joins,
// --vehicle-leaves). Every reader returns nullopt with a message ready to print.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ir/state_vocabulary.h"
#include "sim/fleet/kinematics.h"
#include "sim/geometry/local_frame.h"

namespace csl::sim_runner {

// The speed, and the turn radius derived from it at a constant bank angle
// (r = v^2 / (g tan phi), phi = 22.2 degrees): 100 m at the default 20 m/s.
inline constexpr double kDefaultSpeed = 20.0;
// The speeds a simulated vehicle may be given (fleet file velocity, --vehicle-joins
// SPEED), m/s: at 1 m/s the turn radius is 0.25 m; slower ones round it towards 0.
inline constexpr ir::ValueRange kFleetSpeedRange{1, 1'000};
// The turn radii --turn-radius may set, metres (a radius near 0 divides Dubins lengths
// by nearly 0: positions would become NaN).
inline constexpr ir::ValueRange kTurnRadiusRange{1, 100'000};
double turn_radius_for_speed(double speed);

struct VehicleSpec {
  std::string id;
  sim::GeoPosition position;  // alt: absolute, metres
  double yaw_degrees = 0;     // clockwise from north
  sim::VehicleParams params;
};

// A vehicle at `where` (alt: absolute metres, the frame's origin at altitude 0) with yaw
// degrees from north, speed m/s and the turn radius given or turn_radius_for_speed(speed).
VehicleSpec make_vehicle(std::string id, sim::GeoPosition where, double yaw, double speed,
                         std::optional<double> turn_radius);

// A fleet file is a Resource_State document (the paper's DTD, unchanged): one RESOURCE per
// vehicle with agent_id, lat, lon, alt, yaw (default 0 = north) and velocity (m/s,
// default 20, in kFleetSpeedRange), every number in its range (frontend/xml/state_xml.h,
// errors at the attribute). The turn radius is turn_radius_for_speed(velocity), or `turn_radius` for
// every vehicle when given (cslrun --turn-radius).
std::optional<std::vector<VehicleSpec>> read_fleet_file(const std::string& path,
                                                        std::optional<double> turn_radius,
                                                        std::string& error);

// --patch T:FILE. The file is read now, so a missing one is reported before the run.
struct TimedPatch {
  double time = 0;
  std::string path;
  std::string text;
};
std::optional<TimedPatch> parse_timed_patch(std::string_view argument, std::string& error);

// --vehicle-leaves T:ID: at time T the vehicle stops flying and answering (removed
// without a word: the CCS finds out by its timeout). --vehicle-joins
// T:ID:LAT:LON:YAW[:SPEED]: at time T a new vehicle appears there and starts bidding.
struct FleetEvent {
  enum class Kind { Join, Leave };
  Kind kind = Kind::Join;
  double time = 0;
  VehicleSpec vehicle;  // Leave: the id only
};
std::optional<FleetEvent> parse_vehicle_leaves(std::string_view argument, std::string& error);
std::optional<FleetEvent> parse_vehicle_joins(std::string_view argument,
                                              std::optional<double> turn_radius,
                                              std::string& error);

}  // namespace csl::sim_runner
