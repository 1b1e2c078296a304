#pragma once
// The workload of the paper's experiment (section V): three vehicles whose start positions,
// and the visit points, are uniform over a 10 km x 10 km area; missions come in batches:
// during one minute, each second a visit-point mission is created with probability 0.1
// (at a uniform instant within that second); when the minute is over, every mission of the
// batch runs to completion before the next batch starts. A seed makes it repeatable: the
// generator is a mt19937_64 with its own uniform mapping (no std distributions, whose
// output differs between standard libraries).
#include <cstdint>
#include <string>
#include <vector>

#include "sim/geometry/local_frame.h"
#include "sim/geometry/pose.h"

namespace csl::experiment {

struct WorkloadOptions {
  std::uint64_t seed = 1;
  int batches = 32;
  int vehicles = 3;
  double side = 10000;             // metres: the square area, centred on the origin
  double batch_seconds = 60;       // arrivals during this long
  double probability = 0.1;        // per second, of one mission
  double origin_lat = 35.7163;     // the paper's Camp Roberts example
  double origin_lon = -120.7679;
  double speed = 20;               // m/s (sim_runner's default vehicle)
  double turn_radius = 100;        // m
};

struct Arrival {
  std::string mission;  // mission id, e.g. "visit-b03-05"
  std::string task;     // task id, e.g. "b03-05"
  double offset = 0;    // seconds after the batch starts
  sim::Vec2 point;      // local frame, metres
};

struct Batch {
  int index = 0;  // 0-based
  std::vector<Arrival> arrivals;  // in time order
};

struct StartVehicle {
  std::string id;  // "uav1", ...
  sim::Pose pose;  // local frame
};

struct Workload {
  WorkloadOptions options;
  std::vector<StartVehicle> vehicles;
  std::vector<Batch> batches;
  [[nodiscard]] sim::LocalFrame frame() const {
    return sim::LocalFrame(options.origin_lat, options.origin_lon, 0);
  }
  [[nodiscard]] int missions() const;
};

[[nodiscard]] Workload generate_workload(const WorkloadOptions& options);

// The RPL patch that adds one arrival's mission (TRAVEL DIMENSION 0, its point in lat/lon
// through `frame`) and its task with a token, as a user would write it.
[[nodiscard]] std::string mission_patch(const Arrival& arrival, const sim::LocalFrame& frame);

}  // namespace csl::experiment
