#pragma once
// The boundary between the Publisher and the Collaborative Control System (the paper's
// Figure 1 and section IV.B). Each cycle the engine publishes its Task_State and then
// collects what the CCS reports: task status changes (assigned with agent/step/cost, done, back to todo) and
// the fleet's Resource_State. The simulated fleet implements this in-process; a DDS
// transport with one process per vehicle implements the same interface.
#include <optional>
#include <vector>

#include "ir/state_documents.h"
#include "runtime/core/ccs_report.h"  // CcsReport: the data, kept in the pure core

namespace csl::runtime {

class CcsPort {
 public:
  virtual ~CcsPort() = default;
  // The first call carries every task; later calls carry the tasks that were created or
  // changed (status, definition by a mission update, cancellation) since the previous
  // call, so a cycle costs in proportion to what changed, not to the controller's size.
  // Non-terminal tasks carry their definition (TaskRecord::definition).
  virtual void publish(const ir::TaskState& changed) = 0;
  virtual CcsReport collect() = 0;
  // true: the port is deterministic in what it is published (the simulated fleet and its
  // allocator), and a restart resumes it by replaying the journaled run through it:
  // publish() and collect() for every committed cycle, each report compared with the
  // journaled one (recovery.h, PortReplay). false (the default): the port keeps no state
  // the run depends on, or keeps it itself; after a restart it is published the whole
  // Task_State first and goes on from there (TestCcs, DDS).
  [[nodiscard]] virtual bool resumes_by_replay() const { return false; }
};

// A port that publishes to nobody and reports nothing: tasks stay todo (cslrun without a
// CCS plugin, and tests).
class NullCcs final : public CcsPort {
 public:
  void publish(const ir::TaskState& /*changed*/) override {}
  CcsReport collect() override { return {}; }
};

}  // namespace csl::runtime
