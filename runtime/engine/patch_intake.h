#pragma once
// Step (1) of the Publisher cycle for one RPL file: parse, check and apply it all or
// nothing through the core, and turn the outcome into journal records. No I/O: the
// file was read by RplFolder::poll; the caller writes the rejection file and commits.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "runtime/core/patch.h"
#include "runtime/core/csl_state.h"
#include "runtime/engine/journal_records.h"
#include "runtime/engine/patch_reviewer.h"
#include "runtime/engine/rpl_folder.h"
#include "support/source.h"

namespace csl::runtime {

struct PatchIntake {
  PatchRecord record;
  std::vector<TaskEventRecord> events;  // tasks created and cancelled (applied only)
  std::string rejection_text;           // what goes into N.xml.rejected.txt (rejected only)
};

// How a program is applied to a state: runtime::apply_patch (tests count the calls).
using ApplyPatch = std::function<PatchResult(CslState&, const ast::RplProgram&, double)>;

// `poll` is Ready or Unreadable. The patch counts as added at `now` (the cycle's time).
// With a reviewer, the program is applied once, to a copy of `state`, which replaces
// `state` when the reviewer accepts (patch_reviewer.h); without one, in place.
PatchIntake take_patch(CslState& state, SourceManager& sources, const RplPoll& poll,
                       std::int64_t cycle, double now, PatchReviewer* reviewer = nullptr,
                       const ApplyPatch& apply = apply_patch);

}  // namespace csl::runtime
