#pragma once
// The boundary between the Publisher and the Collaborative Control System (the paper's
// Figure 1 and section IV.B). Each cycle the engine publishes its Task_State (every
// task, with the definition of each non-terminal one) and then collects what the CCS
// reports: task status changes (assigned with agent/step/cost, done, back to todo) and
// the fleet's Resource_State. The simulated fleet implements this in-process; a DDS
// transport with one process per vehicle implements the same interface.
#include <optional>
#include <vector>

#include "ir/state.h"

namespace csl::runtime {

struct CcsReport {
  // Records for tasks whose status, agent, step or cost changed since the last report.
  // The engine stays the authority: it ignores changes to terminal tasks and to tasks it
  // does not know, and it never takes "cancelled" from the CCS.
  std::vector<ir::TaskRecord> task_updates;
  std::optional<ir::ResourceState> resources;  // the latest fleet state, if any came
};

class CcsPort {
 public:
  virtual ~CcsPort() = default;
  virtual void publish(const ir::TaskState& tasks) = 0;
  virtual CcsReport collect() = 0;
};

}  // namespace csl::runtime
