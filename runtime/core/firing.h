#pragma once
// Conditions, actions and firing (docs/SEMANTICS.md section 4).
#include <optional>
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
  std::optional<GeoPoint> placed_at;  // an `at signal` mission's task: its point
};

struct Firing {
  TransitionId transition;
  std::string transition_id;
  double time = 0;
  std::vector<RemovedToken> removed;  // in removal order (input arcs in added order)
  std::vector<CreatedTask> created;   // output arcs in added order
  // Signals its arcs with `clear` cleared (docs/SEMANTICS.md section 10), in arc order;
  // fire() applies them after its last firing.
  std::vector<std::string> cleared;
};

// The point a task of `mission` created now would take: its signal's last point for an
// `at signal` mission (nullopt when the signal has none), nullopt for others.
std::optional<GeoPoint> placement(const CslState& state, ir::MissionId mission);
// Whether an output arc can create its task now: false for an `at signal` mission whose
// signal has no point yet (docs/SEMANTICS.md section 10).
bool can_place(const CslState& state, ir::MissionId mission);

// Whether one input arc's condition holds now (O(1)).
bool arc_holds(const CslState& state, ir::InputArcId arc, double now);
// At least one live input arc, and every one holds.
bool is_enabled(const CslState& state, TransitionId transition, double now);

// Fires up to max_firings enabled transitions (each at most once per call), scanning in
// added order from the one after the last that fired (round robin).
// Signals are read as they were when the call began: the clears of its firings are
// applied after the last one, each listed in `signal_changes` when given.
std::vector<Firing> fire(CslState& state, double now, int max_firings = 1,
                         std::vector<SignalChange>* signal_changes = nullptr);

}  // namespace csl::runtime
