#pragma once
// The engine's hook for watching a run: after start-up and after every cycle the engine
// hands the observer a view of its state, on the engine's thread. The operator server
// implements it (server/snapshot_store.h): it copies what it needs into an immutable
// snapshot and returns, so readers never hold the engine up. cslrun wires the two
// together; without an observer nothing is published.
#include <cstdint>
#include <memory>
#include <string>

#include "runtime/core/csl_state.h"
#include "runtime/engine/cycle_timer.h"
#include "runtime/engine/journal_records.h"

namespace csl::runtime {

// The output documents as the engine last rendered them (outputs.h), canonical XML.
// Immutable and shared: an observer keeps the pointers, it need not copy the texts.
struct DocumentTexts {
  std::shared_ptr<const std::string> controller, tasks, resources, tokens;
};

struct CycleView {
  std::int64_t cycle = 0;  // -1 before the first cycle
  double time = 0;
  const CslState& state;
  bool state_changed = false;      // controller, tasks or tokens may differ from the last view
  bool resources_changed = false;  // a Resource_State came in
  const CycleRecord* record = nullptr;  // what the cycle did; null at start-up
  DocumentTexts documents;
  std::int64_t next_rpl = 1;
  // The engine's cycle timers (wall clock, and the CPU time its thread used), the same
  // objects in every view: an observer keeps the pointers and reads them on any thread,
  // whenever it wants (cycle_timer.h); the engine computes no summary for it.
  std::shared_ptr<const CycleTimer> cycle_timer, cycle_cpu_timer;
};

class StateObserver {
 public:
  virtual ~StateObserver() = default;
  // Must return quickly: the next cycle waits for it.
  virtual void published(const CycleView& view) = 0;
};

}  // namespace csl::runtime
