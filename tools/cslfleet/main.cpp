// cslfleet: starts one cslvehicle per vehicle of a fleet. All the work is in
// driver/cslfleet; this file installs the signal handlers and finds the cslvehicle
// beside this program.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <iostream>

#include "driver/child_process.h"
#include "driver/command_line.h"
#include "driver/cslfleet/cslfleet.h"

namespace {
std::atomic<bool> g_stop{false};
extern "C" void request_stop(int /*signal*/) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  // cslvehicle beside cslfleet (installed), or in the build tree's tools/cslvehicle.
  const std::string vehicle = csl::driver::sibling_program("cslvehicle");
  return csl::driver::run_main("cslfleet", std::cerr, [&] {
    return csl::driver::run_cslfleet(argc, argv, std::cout, std::cerr, g_stop, vehicle);
  });
}
