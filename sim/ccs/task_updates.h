#pragma once
// What a CCS tells the engine about tasks, for the central (ccs.h) and the distributed
// CCS (sim/runner/distributed_allocator.cpp) alike: one record per change of a task's
// status, agent, step or cost, compared with what was reported last for it (or, for a
// task not reported yet, with the record as published). A change of status is stamped
// with the time it was seen.
#include <map>
#include <string>
#include <vector>

#include "ir/state_documents.h"

namespace csl::ccs {

class TaskUpdates {
 public:
  // Reports `desired` if it differs (ir::same_allocation) from the last report of that
  // task or, when there is none, from `published` (null: a task never published).
  void report(const ir::TaskRecord& desired, const ir::TaskRecord* published, double now);
  // The task was done at `now`: its last record (or `published`) with status done.
  void done(const std::string& task, const ir::TaskRecord* published, double now);
  // The last record reported for the task, or null.
  [[nodiscard]] const ir::TaskRecord* last(const std::string& task) const;
  // The records reported since the last call.
  [[nodiscard]] std::vector<ir::TaskRecord> take();

 private:
  std::map<std::string, ir::TaskRecord> reported_;
  std::vector<ir::TaskRecord> updates_;
};

// What a CCS port passes on to the engine of the updates its CCS reports, for the
// simulated fleet (sim/runner/fleet_port.h) and the DDS port (dds/engine_port.h) alike: a
// task moving from one vehicle to another goes through todo (the paper's hand-over), and
// a change of cost alone (as vehicles move) only when it is large, so that idle cycles
// stay idle in the journal.
class ForwardedUpdates {
 public:
  [[nodiscard]] std::vector<ir::TaskRecord> forward(std::vector<ir::TaskRecord> updates);

 private:
  std::map<std::string, ir::TaskRecord> forwarded_;  // the last update passed on per task
};

}  // namespace csl::ccs
