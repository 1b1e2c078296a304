#pragma once
// The exact optimum of the fleet's own model, for the allocation-quality study: the least
// makespan over every assignment of a batch's tasks to the vehicles and every order, each
// plan costed by the given CostModel (DubinsCostModel: what the vehicles fly, each visit
// point reached by the shortest free-heading Dubins path from where the last one left
// the vehicle). Unlike exact_dubins (sim/ccs/exact_dubins.h), which also chooses the
// heading a vehicle arrives with at each point, this is what a task order can achieve
// with the fleet's visit-point primitive, so no allocator can beat it.
//
// Depth-first branch and bound: vehicle by vehicle, each plan grown one task at a time;
// a branch is cut when a plan's time reaches the best makespan found, or when some task
// left is farther (straight line) from every vehicle still to plan than the best allows.
// Started from an upper bound (e.g. the improved allocator's makespan), it only looks for
// strictly better allocations, which prunes most of the tree.
#include <cstdint>

#include "sim/ccs/cost_model.h"
#include "sim/ccs/problem.h"

namespace csl::experiment {

struct FleetOptimum {
  double makespan = 0;            // seconds
  bool proven = false;            // the search finished within max_evaluations
  std::int64_t evaluations = 0;   // CostModel::append calls
};

// upper_bound: the makespan of a known allocation of every task (seconds). At most
// kExactMaxTasks (16) tasks, travel tasks only (an empty result: proven false).
[[nodiscard]] FleetOptimum fleet_optimum(const ccs::Problem& problem, const ccs::CostModel& model,
                                         double upper_bound,
                                         std::int64_t max_evaluations = 20'000'000);

}  // namespace csl::experiment
