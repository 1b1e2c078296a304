#pragma once
// cslrun: the CSL execution engine on the command line. All of it is here, as a library,
// so that tests run it in-process and other CCS implementations plug in (ccs_plugin.h).
//
//   cslrun [--initial MCL] --rpl-dir DIR --out DIR [--period S] [--until S]
//          [--clock wall|simulated] [--max-firings N] [--test-ccs SCRIPT] [--quiet]
//
// Exit codes: 0 ok (also after SIGINT/SIGTERM: the cycle in flight is finished and
// committed), 1 runtime error (unwritable --out, a bad initial controller, a journal of
// another run), 2 usage.
#include <atomic>
#include <iosfwd>
#include <memory>
#include <vector>

#include "tools/cslrun/ccs_plugin.h"

namespace csl::tools {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitUsage = 2;

// `stop` (may be null): set by a signal handler to end the run after the current cycle.
int run_cslrun(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
               std::vector<std::unique_ptr<CcsPlugin>> plugins,
               const std::atomic<bool>* stop = nullptr);

}  // namespace csl::tools
