// cslrun: the CSL execution engine. All the work is in driver/cslrun; this file installs
// the signal handlers and lists the CCS plugins.
#include <malloc.h>

#include <csignal>
#include <iostream>

#include "driver/command_line.h"
#include "driver/cslrun/cslrun.h"
#include "driver/cslrun/dds_plugin.h"
#include "driver/cslrun/sim_plugin.h"
#include "driver/cslrun/test_ccs_plugin.h"

namespace {
// The one process-wide flag a signal handler may set; the engine reads it between cycles.
std::atomic<bool> g_stop{false};
extern "C" void request_stop(int /*signal*/) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  // Large blocks come from the heap rather than each from a mapping of its own: start-up
  // builds and frees several things of the controller's size (its text, the parsed
  // document, the Net, the rendered outputs), and every fresh mapping is paid again in
  // page faults, where a freed heap block is reused as it is. A third less CPU for a
  // 100,000-mission controller (docs/PERFORMANCE.md); run_cslrun gives the free memory
  // back to the system once the engine has started (malloc_trim).
  mallopt(M_MMAP_MAX, 0);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  return csl::driver::run_main("cslrun", std::cerr, [&] {
    std::vector<std::unique_ptr<csl::driver::CcsPlugin>> plugins;
    plugins.push_back(csl::driver::make_test_ccs_plugin());
    plugins.push_back(csl::driver::make_sim_plugin());  // --sim [--fleet FILE]
    plugins.push_back(csl::driver::make_dds_plugin());  // --dds [--domain N]
    return csl::driver::run_cslrun(argc, argv, std::cout, std::cerr, std::move(plugins), &g_stop);
  });
}
