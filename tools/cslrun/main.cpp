// cslrun: the CSL execution engine. All the work is in cslrun_app; this file installs
// the signal handlers and lists the CCS plugins.
#include <csignal>
#include <iostream>

#include "tools/cslrun/cslrun_app.h"
#include "sim/runner/sim_plugin.h"
#include "tools/cslrun/test_ccs_plugin.h"

namespace {
// The one process-wide flag a signal handler may set; the engine reads it between cycles.
std::atomic<bool> g_stop{false};
extern "C" void request_stop(int /*signal*/) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::vector<std::unique_ptr<csl::tools::CcsPlugin>> plugins;
  plugins.push_back(csl::tools::make_test_ccs_plugin());
  plugins.push_back(csl::sim_runner::make_sim_plugin());  // --sim --fleet FILE
  return csl::tools::run_cslrun(argc, argv, std::cout, std::cerr, std::move(plugins), &g_stop);
}
