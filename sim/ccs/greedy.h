#pragma once
// The centralised multi-step greedy (docs/SEMANTICS.md section 7, the paper's [17]), the
// reference allocation that the distributed protocol reproduces.
//
// Starting from `prefixes` (per agent, task indices already in its plan, e.g. the task
// it is flying), repeatedly choose the (agent, task) pair whose append gives the least
// resulting completion time of that agent (plan completion time + step cost / speed),
// ties by agent index then task index (= id order, see make_problem), until every task
// is planned or no agent can take more (all plans closed by a track task).
//
// Incremental: each agent keeps a min-heap over the open tasks of its completion time
// with that task. Appending to agent a changes only a's end pose, so only a's heap is
// rebuilt (O(T)); other heaps drop entries of taken tasks lazily. Entries start as
// CostModel::lower_bound values and are replaced by the exact append cost only when they
// reach the top, so most Dubins costs are never computed. Choosing a pair scans the heap
// tops (O(A)). Worst case O(A*T + T^2) cost evaluations and O(T*(A + T log T)) overall.
#include "sim/ccs/cost_model.h"
#include "sim/ccs/plan.h"
#include "sim/ccs/problem.h"

namespace csl::ccs {

[[nodiscard]] Allocation greedy_allocate(const Problem& problem, const CostModel& model,
                                         const TaskOrders& prefixes = {});

}  // namespace csl::ccs
