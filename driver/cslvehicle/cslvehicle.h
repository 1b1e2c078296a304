#pragma once
// cslvehicle: one vehicle as one process over DDS (dds/vehicle_node.h; docs/DDS.md).
//   cslvehicle --id ID --lat LAT --lon LON [--alt A] [--yaw DEG] [--velocity V]
//              [--turn-radius M] [--domain N] [--speed X] [--drop P] [--lease S]
//              [--round S] [--seed N] [--duplicate-confirm S] [--dds-config FILE] [--quiet]
// Runs until `stop` becomes true (SIGINT, SIGTERM), or until it yields its id to another
// process that uses it (kExitDuplicateId).
#include <atomic>
#include <iosfwd>

namespace csl::driver {

// cslvehicle's exit status when another vehicle process, started earlier, uses its id on
// its domain (docs/DDS.md, "One process per vehicle id"); besides 0, 1 and 2
// (driver/command_line.h).
inline constexpr int kExitDuplicateId = 3;

int run_cslvehicle(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
                   const std::atomic<bool>& stop);

}  // namespace csl::driver
