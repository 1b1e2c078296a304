#pragma once
// cslfleet up --fleet FLEET.xml [--domain N] [--speed X] [--drop P] [--lease S]
//              [--turn-radius M] [--dds-config FILE] [--cslvehicle PATH] [--quiet]
// Starts one cslvehicle process per RESOURCE of the fleet file (a Resource_State, as
// cslrun --sim --fleet reads it), prints each one's pid and status, reports a vehicle
// that dies (it is not restarted), and on `stop` (SIGINT, SIGTERM) stops them all
// (SIGTERM, then SIGKILL after 5 s). Exit 0 when stopped; 1 when every vehicle died or
// one could not be started. docs/DDS.md.
// cslfleet signal NAME ...: publishes one change of an external signal over DDS
// (signal_command.h).
#include <atomic>
#include <iosfwd>
#include <string>

namespace csl::driver {

// `vehicle_program`: the cslvehicle to start unless --cslvehicle is given.
int run_cslfleet(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
                 const std::atomic<bool>& stop, const std::string& vehicle_program);

}  // namespace csl::driver
