#pragma once
// Re-planning as agents move, with hysteresis so that plans do not churn.
//
// Each call costs everything from the agents' current poses and compares two candidates:
//  - the incumbent: the current plans (task orders), re-costed from the current poses,
//    without tasks that are no longer open, then extended by the greedy with the open
//    tasks no plan holds (new tasks, tasks of agents that left);
//  - the challenger: a fresh greedy allocation in which only the started steps (the
//    first step of an agent that is flying it) are kept.
// The challenger replaces the incumbent only if its makespan is lower by more than
//   max(relative * incumbent makespan, absolute_seconds),
// so small improvements (noise from the agents' motion) never move a task. A started
// step is never taken from its agent: both candidates keep it first in that agent's plan;
// it goes back to the pool only when the agent leaves (it is then not in the Problem).
#include <vector>

#include "sim/ccs/cost_model.h"
#include "sim/ccs/local_search.h"
#include "sim/ccs/plan.h"
#include "sim/ccs/problem.h"

namespace csl::ccs {

struct HysteresisOptions {
  double relative = 0.05;        // 5% of the incumbent's makespan
  double absolute_seconds = 2.0; // and at least this much
};

struct ReplanResult {
  Allocation allocation;  // the one to fly
  bool replaced = false;  // the challenger won
  Objective incumbent;
  Objective challenger;
};

// current: per agent (Problem order) its current task order, indices into Problem::tasks
// (entries that are out of range are dropped). started[a]: agent a is flying its first
// step (current[a][0]). kind: how the challenger is built (Improved: the greedy followed by
// the local search of local_search.h, started steps pinned); the incumbent is always
// extended by the greedy.
[[nodiscard]] ReplanResult replan(const Problem& problem, const CostModel& model,
                                  const TaskOrders& current, const std::vector<bool>& started,
                                  const HysteresisOptions& options = {},
                                  AllocatorKind kind = AllocatorKind::Greedy);

}  // namespace csl::ccs
