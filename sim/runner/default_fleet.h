#pragma once
// The fleet of `cslrun --sim MISSION` when no --fleet file is given (docs/SIMULATOR.md):
// `count` vehicles at the default speed, kDefaultFleetDistance south-west of the centre of
// the controller's points, heading north-east towards it, kDefaultFleetSpacing apart.
#include <optional>
#include <string>
#include <vector>

#include "ir/ast.h"
#include "sim/runner/sim_inputs.h"

namespace csl::sim_runner {

inline constexpr int kDefaultFleetSize = 2;
inline constexpr int kMaxDefaultFleetSize = 100;  // cslrun --vehicles N: 1..100
inline constexpr double kDefaultFleetDistance = 3000;  // metres from the centre
inline constexpr double kDefaultFleetSpacing = 200;    // metres between vehicles

// The centre of the bounding box of every point of the controller's primitive missions
// (at any depth); nothing when it has none.
std::optional<sim::GeoPosition> centre_of_points(const ast::MclDocument& controller);

// `count` (1..kMaxDefaultFleetSize) vehicles uav1..uavN around `centre`, as described
// above; the turn radius as in read_fleet_file.
std::vector<VehicleSpec> default_fleet(const sim::GeoPosition& centre, int count,
                                       std::optional<double> turn_radius);

}  // namespace csl::sim_runner
