// cslvehicle: one vehicle process over DDS. All the work is in driver/cslvehicle; this
// file installs the signal handlers.
#include <atomic>
#include <csignal>
#include <iostream>

#include "driver/command_line.h"
#include "driver/cslvehicle/cslvehicle.h"

namespace {
std::atomic<bool> g_stop{false};
extern "C" void request_stop(int /*signal*/) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  return csl::driver::run_main("cslvehicle", std::cerr, [&] {
    return csl::driver::run_cslvehicle(argc, argv, std::cout, std::cerr, g_stop);
  });
}
