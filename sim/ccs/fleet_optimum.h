#pragma once
// The exact optimum of the fleet's own model: the least makespan over every assignment
// of the tasks to the agents and every order, each plan costed by the given CostModel
// (DubinsCostModel: what the vehicles fly, each visit point reached by the shortest
// free-heading Dubins path from where the last one left the vehicle). Unlike exact_dubins
// (exact_dubins.h), which also chooses the heading a vehicle arrives with at each point,
// this is what a task order can achieve with the fleet's visit-point primitive, so no
// allocator can beat it. Used by the central allocator on small batches (allocate,
// local_search.h: "exact where it fits") and by the allocation-quality study.
//
// Depth-first branch and bound: agent by agent, each plan grown one task at a time after
// its prefix; a branch is cut when a plan's time reaches the best makespan found, or when
// some task left is farther (straight line) from every agent still to plan than the best
// allows. Started from an upper bound (e.g. the improved allocator's makespan), it only
// looks for strictly better allocations, which prunes most of the tree. Every allocation
// it returns is complete and valid, also when the evaluation budget ran out (proven false).
#include <cstdint>
#include <optional>

#include "sim/ccs/cost_model.h"
#include "sim/ccs/plan.h"
#include "sim/ccs/problem.h"

namespace csl::ccs {

struct FleetOptimum {
  double makespan = 0;            // seconds
  bool proven = false;            // the search finished within max_evaluations
  std::int64_t evaluations = 0;   // CostModel::append calls
  // The task orders (prefixes included) of an allocation strictly better than the upper
  // bound, if one was found.
  std::optional<TaskOrders> orders;
};

// upper_bound: the makespan of a known allocation of every task (seconds). prefixes[a]:
// task indices agent a does first, in that order (pinned; e.g. the task it is flying).
// At most kExactMaxTasks (16) tasks outside the prefixes, travel tasks only (otherwise an
// empty result: proven false).
[[nodiscard]] FleetOptimum fleet_optimum(const Problem& problem, const CostModel& model,
                                         double upper_bound,
                                         std::int64_t max_evaluations = 20'000'000,
                                         const TaskOrders& prefixes = {});

}  // namespace csl::ccs
