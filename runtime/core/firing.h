#pragma once
// Conditions, actions and firing (docs/SEMANTICS.md section 4).
#include <string>
#include <vector>

#include "runtime/core/csl_state.h"

namespace csl::runtime {

struct RemovedToken {
  TaskId task;
  std::string task_id;
  std::string mission_id;
};

struct CreatedTask {
  TaskId task;
  std::string task_id;
  std::string mission_id;
};

struct Firing {
  TransitionId transition;
  std::string transition_id;
  double time = 0;
  std::vector<RemovedToken> removed;  // in removal order (input arcs in added order)
  std::vector<CreatedTask> created;   // output arcs in added order
};

// Whether one input arc's condition holds now (O(1)).
bool arc_holds(const CslState& state, ir::InputArcId arc, double now);
// At least one live input arc, and every one holds.
bool is_enabled(const CslState& state, TransitionId transition, double now);

// Fires up to max_firings enabled transitions (each at most once per call), scanning in
// added order from the one after the last that fired (round robin).
std::vector<Firing> fire(CslState& state, double now, int max_firings = 1);

}  // namespace csl::runtime
