#pragma once
// cslvehicle: one vehicle as one process over DDS (dds/vehicle_node.h; docs/DDS.md).
//   cslvehicle --id ID --lat LAT --lon LON [--alt A] [--yaw DEG] [--velocity V]
//              [--turn-radius M] [--domain N] [--speed X] [--drop P] [--lease S]
//              [--round S] [--seed N] [--dds-config FILE] [--quiet]
// Runs until `stop` becomes true (SIGINT, SIGTERM).
#include <atomic>
#include <iosfwd>

namespace csl::driver {

int run_cslvehicle(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
                   const std::atomic<bool>& stop);

}  // namespace csl::driver
