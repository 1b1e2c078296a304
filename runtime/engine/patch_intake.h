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

// `poll` is Ready or Unreadable. The patch counts as added at `now` (the cycle's time).
PatchIntake take_patch(CslState& state, SourceManager& sources, const RplPoll& poll,
                       std::int64_t cycle, double now);

}  // namespace csl::runtime
