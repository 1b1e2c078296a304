#pragma once
// What the CCS reports to the engine in one cycle (the data half of the CCS port,
// runtime/engine/ccs_port.h). It lives in runtime/core so that the pure core can apply
// it (apply_ccs_report) without depending on the engine.
#include <optional>
#include <vector>

#include "ir/state_documents.h"

namespace csl::runtime {

struct CcsReport {
  // Records for tasks whose status, agent, step or cost changed since the last report.
  // The engine stays the authority: it ignores changes to terminal tasks and to tasks it
  // does not know, and it never takes "cancelled" from the CCS.
  std::vector<ir::TaskRecord> task_updates;
  std::optional<ir::ResourceState> resources;  // the latest fleet state, if any came
};

}  // namespace csl::runtime
