// cslfleet: starts one cslvehicle per vehicle of a fleet. All the work is in
// driver/cslfleet; this file installs the signal handlers and finds the cslvehicle
// beside this program.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>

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
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::string vehicle = "cslvehicle";
  for (const char* relative : {"cslvehicle", "../cslvehicle/cslvehicle"}) {
    const std::filesystem::path candidate = self.parent_path() / relative;
    if (!ec && std::filesystem::exists(candidate, ec)) {
      vehicle = candidate.lexically_normal().string();
      break;
    }
  }
  return csl::driver::run_main("cslfleet", std::cerr, [&] {
    return csl::driver::run_cslfleet(argc, argv, std::cout, std::cerr, g_stop, vehicle);
  });
}
