#pragma once
// The proposal of one proposer in the plan-consensus protocol (protocol_agent.h): the
// allocation problem of an epoch, built from every member's start state and the epoch's
// tasks, solved by the improved allocator (best_allocate, local_search.h: greedy, local
// search, exact where it fits), the local search's perturbations seeded by the proposer's
// rank so that the proposers search differently. A deterministic function of its inputs.
//
// A member that is flying a step of its own starts where that step ends, busy_seconds
// later: the step is a pinned first step of fixed cost (busy_seconds * speed metres),
// which the allocators see as a task of the problem that only this member holds.
#include <map>
#include <string>
#include <vector>

#include "sim/ccs/cost_model.h"
#include "sim/ccs/local_search.h"
#include "sim/ccs/protocol_messages.h"

namespace csl::ccs {

// The definitions of the tasks, by id, as the Task_State gives them to every agent.
using TaskBook = std::map<std::string, sim::TaskGeometry>;

// states[i]: the start state of epoch.members[i]. Tasks of the epoch without a definition
// in `book` are left out.
[[nodiscard]] Proposal propose(const SharedEpoch& epoch, const std::vector<StartState>& states,
                               const TaskBook& book, const CostModel& model, int rank,
                               const ExactFitOptions& exact = {},
                               const LocalSearchOptions& search = {});

}  // namespace csl::ccs
