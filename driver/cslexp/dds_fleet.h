#pragma once
// cslexp table2 --transport dds (docs/EXPERIMENTS.md): the workload's vehicles as
// cslvehicle processes, started by one `cslfleet up` (docs/DDS.md) on a fleet file
// written into the run's folder (fleet.xml; its output and the vehicles' status lines,
// whom each hears, what it flies and has done, go to fleet.log there), and the engine's
// CCS port to them (dds::EnginePort). The fleet is ready when every vehicle's
// heartbeat has reached the port and the vehicles share an epoch (dds/epoch_watch.h);
// it ends (SIGTERM to cslfleet, which stops its vehicles;
// SIGKILL after kStopSeconds) when the run drops it.
#include <optional>
#include <string>

#include "dds/topics.h"
#include "experiment/engine_run.h"

namespace csl::driver {

struct DdsFleetOptions {
  std::string cslfleet = "cslfleet";  // the program
  int domain = 0;
  double speed = 20;   // simulated seconds per wall second (every vehicle's --speed)
  double drop = 0;     // each vehicle's --drop
  double lease_seconds = dds::kDefaultLeaseSeconds;
  std::optional<std::string> config;  // --dds-config FILE
  double join_seconds = 60;  // wall seconds for every vehicle to join, else an error
};

// Wall seconds cslfleet is given to stop its vehicles before it is killed.
inline constexpr double kStopSeconds = 10;

[[nodiscard]] experiment::ExternalFleetFactory dds_fleet(DdsFleetOptions options);

}  // namespace csl::driver
