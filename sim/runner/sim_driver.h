#pragma once
// `cslrun --sim` as a library entry point: the engine (runtime/engine/engine.h) run
// against the simulated fleet (SimPlugin), with cslrun's options (--initial, --rpl-dir,
// --out, --period, --max-firings, --quiet, --no-sync) and --until S|done. The scenario
// tests and the `cslsim` program call it; it does what tools/cslrun/cslrun_app.cpp does,
// plus the plugin's run hooks (clock, done, after_run), which cslrun does not call yet.
#include <atomic>
#include <iosfwd>

namespace csl::sim_runner {

// Exit codes as cslrun: 0 ok, 1 runtime error, 2 usage.
int run_sim(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
            const std::atomic<bool>* stop = nullptr);

}  // namespace csl::sim_runner
