#pragma once
// Timed patches: RPL files the engine itself writes into its RPL folder at given cycle
// times (cslrun --sim --patch T:FILE), so that they go the way a user's patch goes: read
// from the folder, parsed, checked, applied or rejected, and journaled.
//
// Exactly once, across restarts: in the cycle a patch falls due (the first whose time is
// >= T, after the CCS step), its number N is chosen and journaled with the cycle
// (SubmissionRecord); N.xml is written after the commit. A restart skips every journaled
// patch and writes again any journaled N.xml that a crash kept from being written. The
// engine reads N.xml from the next cycle on.
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/engine/journal_records.h"
#include "runtime/engine/rpl_folder.h"

namespace csl::runtime {

struct TimedPatch {
  double time = 0;     // seconds of cycle time
  std::string source;  // where the text came from (a path), for messages and the journal
  std::string text;
};

class TimedPatches {
 public:
  TimedPatches() = default;
  // Patches in time order (ties keep their order).
  explicit TimedPatches(std::vector<TimedPatch> patches);

  // After recovery: takes the journaled submissions. false with `error` when they are not
  // the first patches of this schedule (the run was started with other timed patches).
  bool resume(std::vector<SubmissionRecord> journaled, std::string& error);
  // The patches due by `now` and not yet submitted, each with the number it will be
  // written as (the folder's next free number, never below `next_rpl`); they count as
  // submitted from now on.
  std::vector<SubmissionRecord> take_due(double now, const RplFolder& folder,
                                         std::int64_t next_rpl);
  // Writes N.xml for each record (after its cycle was committed; again after a restart:
  // a file already there with the same text is fine).
  bool write(const std::vector<SubmissionRecord>& records, const RplFolder& folder,
             SyncMode sync, std::string& error) const;

  [[nodiscard]] bool pending() const { return submitted_.size() < patches_.size(); }
  [[nodiscard]] const std::vector<SubmissionRecord>& submitted() const { return submitted_; }

 private:
  std::vector<TimedPatch> patches_;
  std::vector<SubmissionRecord> submitted_;
};

}  // namespace csl::runtime
