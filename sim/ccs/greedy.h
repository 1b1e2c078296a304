#pragma once
// The centralised multi-step greedy (CSL-SEMANTICS.md section 7, the paper's [17]), the
// reference allocation that the distributed protocol reproduces.
//
// Starting from `prefixes` (per agent, task indices already in its plan, e.g. the task
// it is flying), repeatedly choose the (agent, task) pair whose append gives the least
// resulting completion time of that agent (plan completion time + step cost / speed),
// ties by agent index then task index (= id order, see make_problem), until every task
// is planned or no agent can take more (all plans closed by a track task).
//
// Incremental: each agent keeps a min-heap of its completion times for the open tasks.
// Appending to agent a changes only a's end pose, so only a's heap is rebuilt (O(T));
// other heaps drop entries of taken tasks lazily. Choosing a pair scans the heap tops
// (O(A)). Total: O(A*T) cost evaluations to start, O(T) per step, O(T^2 + T*A) overall.
#include "sim/ccs/cost_model.h"
#include "sim/ccs/plan.h"
#include "sim/ccs/problem.h"

namespace csl::ccs {

[[nodiscard]] Allocation greedy_allocate(const Problem& problem, const CostModel& model,
                                         const TaskOrders& prefixes = {});

}  // namespace csl::ccs
