#pragma once
// `cslrun --sim --until done`: the run stops when nothing more can happen by itself
// (docs/SIMULATOR.md). This is the controller's half of that test; the simulator adds
// its own (no timed patch or fleet event still to come, no RPL file waiting).
#include "runtime/core/csl_state.h"

namespace csl::sim_runner {

struct QuiescenceOptions {
  // Open travel tasks keep a run going only if some vehicle can still fly them.
  bool vehicles_available = true;
};

// True when the state cannot change by itself after `now`: no open (todo or assigned)
// travel task of a live mission, no enabled transition, and no transition that a timer
// could still enable (every live status arc of it holds and at least one timer arc has
// not yet expired). Running track tasks alone do not keep it going: they end only by RPL.
[[nodiscard]] bool quiescent(const runtime::CslState& state, double now,
                             QuiescenceOptions options = {});

}  // namespace csl::sim_runner
