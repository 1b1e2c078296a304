#pragma once
// Recovery: rebuild the CslState from the journal by replaying its inputs into a fresh
// state (the core is deterministic): the initial controller at time 0, then in cycle
// order each applied patch's text, each cycle's firings (checked against the journaled
// transition ids) and each CCS report. The result equals the state at the last
// committed cycle.
#include <optional>
#include <string>

#include "frontend/load.h"
#include "runtime/core/csl_state.h"
#include "runtime/engine/ccs_port.h"
#include "runtime/engine/journal.h"
#include "runtime/engine/rpl_folder.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::runtime {

// Loads the initial controller from its text (the Null controller when `name` is empty),
// within the size limits it was first read with.
std::optional<CslState> load_initial(SourceManager& sources, const JournalSetup& setup,
                                     Diagnostics& diags, const frontend::ReadOptions& limits = {});

struct RecoveryStats {
  std::int64_t patches = 0;
  std::int64_t firings = 0;
  std::int64_t reports = 0;
  std::int64_t signals = 0;
  std::int64_t port_cycles = 0;  // cycles replayed through the CCS port (PortReplay)
};

// A port that resumes by replay (CcsPort::resumes_by_replay): the journaled run is
// replayed through it too. For every cycle below `cycles`, at the point of the cycle
// where the live run published (after the cycle's signals, patch and firings), the port
// is published the Task_State as the live run published it (every task in cycle 0, then
// what changed since the previous publish) and collected; its report, less the records
// holding a non-finite number, must equal the journaled report of that cycle (none: an
// empty report). A difference stops the recovery: the port would go on from another
// state than the interrupted run's. Afterwards `mark` is the change mark taken after the
// last publish, from which the engine publishes on.
struct PortReplay {
  CcsPort& port;
  std::int64_t cycles = 0;  // the journal's next_cycle
  double period = 0;
  TaskChangeMark mark;  // out
};

// Replays the journal into `state` (freshly loaded by load_initial). On failure `error`
// says which step diverged: the journal was made by an engine whose core behaved
// differently, and this build cannot continue it.
// `folder` names the replayed files as the live run named them (DIR/N.xml).
// `port`: also replay the run through a port that resumes so (nullptr: none).
bool replay_journal(Journal& journal, CslState& state, SourceManager& sources,
                    const RplFolder& folder, RecoveryStats& stats, std::string& error,
                    PortReplay* port = nullptr);

}  // namespace csl::runtime
