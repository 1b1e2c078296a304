#pragma once
// A deterministic text dump of the whole CslState (net with tombstones and timers,
// symbol tables, tasks, tokens, counters, change log, fresh-id counter, round robin
// position, resources). Two states are identical exactly when their dumps are equal;
// the all-or-nothing tests compare these.
#include <string>

#include "runtime/core/csl_state.h"

namespace csl::runtime {

std::string debug_serialize(const CslState& state);

}  // namespace csl::runtime
