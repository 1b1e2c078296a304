#pragma once
// Step (1) of the Publisher cycle for one RPL file: parse, check and apply it all or
// nothing through the core, and turn the outcome into journal records. No I/O: the
// file was read by RplFolder::poll; the caller writes the rejection file and commits.
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/core/state.h"
#include "runtime/engine/journal_records.h"
#include "runtime/engine/rpl_folder.h"
#include "support/source.h"

namespace csl::runtime {

struct PatchIntake {
  PatchRecord record;
  std::vector<TaskEventRecord> events;  // tasks created and cancelled (applied only)
  std::string rejection_text;           // what goes into N.xml.rejected.txt (rejected only)
};

// The pre-patch check the engine runs on every patch before applying it (the paper's
// conclusion; docs/ANALYSIS.md): its new warnings are journaled with the patch's
// diagnostics and written to the console's progress event.
struct PrePatchPolicy {
  bool check = true;                // run analysis::check_patch before apply_patch
  bool reject_on_warnings = false;  // a patch whose check finds new warnings is rejected
  double period = 0.25;             // for the timer-below-period warning
};

// `poll` is Ready or Unreadable. The patch counts as added at `now` (the cycle's time).
PatchIntake take_patch(CslState& state, SourceManager& sources, const RplPoll& poll,
                       std::int64_t cycle, double now, const PrePatchPolicy& policy = {});

}  // namespace csl::runtime
