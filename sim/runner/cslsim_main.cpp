// cslsim: the engine against the simulated fleet (sim_driver.h); SIGINT/SIGTERM end the
// run after the cycle in flight.
#include <atomic>
#include <csignal>
#include <iostream>

#include "sim/runner/sim_driver.h"

namespace {
std::atomic<bool> g_stop{false};  // the one flag a signal handler may set
extern "C" void request_stop(int /*signal*/) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  return csl::sim_runner::run_sim(argc, argv, std::cout, std::cerr, &g_stop);
}
