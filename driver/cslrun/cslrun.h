#pragma once
// cslrun: the CSL execution engine on the command line. All of it is here, as a library,
// so that tests run it in-process and other CCS implementations plug in (ccs_plugin.h).
//
//   cslrun [MISSION | --initial MCL] [--out DIR] [--rpl-dir DIR] [--period S]
//          [--until S|done] [--clock wall|simulated] [--max-firings N]
//          [--test-ccs SCRIPT | --sim ...] [--quiet]
//          [--serve [ADDR:]PORT [--users FILE] [--speed X] ...]   (the operator server)
//   cslrun users add NAME --role ROLE [--scope ID ...] --file FILE
//
// MISSION, the one positional argument, is the initial controller, and without --out the
// run's outputs go into a new folder runs/NAME (NAME: the file's name without extension;
// NAME-2, NAME-3, ... when it exists), printed at the end. --rpl-dir defaults to OUT/rpl.
//
// Exit codes (driver/command_line.h): 0 ok (also after SIGINT/SIGTERM: the cycle in
// flight is finished and committed), 1 runtime error (unwritable --out, a bad initial
// controller, a journal of another run), 2 usage.
#include <atomic>
#include <iosfwd>
#include <memory>
#include <vector>

#include "driver/command_line.h"
#include "driver/cslrun/ccs_plugin.h"

namespace csl::driver {

// `stop` (may be null): set by a signal handler to end the run after the current cycle.
int run_cslrun(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
               std::vector<std::unique_ptr<CcsPlugin>> plugins,
               const std::atomic<bool>* stop = nullptr);

}  // namespace csl::driver
