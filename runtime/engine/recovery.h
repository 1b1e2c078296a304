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
};

// Replays the journal into `state` (freshly loaded by load_initial). On failure `error`
// says which step diverged: the journal was made by an engine whose core behaved
// differently, and this build cannot continue it.
// `folder` names the replayed files as the live run named them (DIR/N.xml).
bool replay_journal(Journal& journal, CslState& state, SourceManager& sources,
                    const RplFolder& folder, RecoveryStats& stats, std::string& error);

}  // namespace csl::runtime
