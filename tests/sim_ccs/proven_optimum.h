#pragma once
// The fleet-model optimum of a small instance, for the lower bound's tests.
#include "sim/ccs/cost_model.h"
#include "sim/ccs/fleet_optimum.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/problem.h"

namespace csl::ccs::testing {

// The fleet-model optimum, searched from just above the greedy's makespan with a budget
// that small instances never reach (callers assert `proven`).
inline FleetOptimum proven_optimum(const Problem& p, const CostModel& model) {
  return fleet_optimum(p, model, objective(greedy_allocate(p, model)).makespan * (1 + 1e-9),
                       1'000'000'000);
}

}  // namespace csl::ccs::testing
