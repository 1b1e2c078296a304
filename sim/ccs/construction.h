#pragma once
// A start for the local search on large batches (docs/CCS.md, "A partition construction"):
// cluster first, route second, instead of the multi-step greedy that only appends.
//
//  1. Partition. Every task goes to the vehicle whose cell centre is nearest, plus a
//     price per vehicle (a power diagram): the centre is the mean of the vehicle's start
//     (weight anchor_weight) and its tasks' points; the price rises for a vehicle whose
//     estimated route time is above the fleet's mean and falls below it, so the cells
//     balance the routes' times (not their counts). The estimate is a straight-line route
//     from the start (nearest neighbour, then 2-opt) plus turn_weight x the turn radius x
//     the heading changes at its corners (the start's heading included). `rounds` rounds
//     with a step that shrinks; the partition with the least estimated makespan is kept.
//  2. Route. Each vehicle's tasks are searched on their own by the local search
//     (local_search.h, one vehicle, no kicks), costed by the model, so the routes are
//     priced as flown (Dubins with DubinsCostModel), from two starts: the estimate's order
//     and the model's nearest neighbour (the greedy on that one vehicle); the better is
//     kept.
//
// Deterministic (no clock, no random numbers). Only for batches whose tasks are all visit
// points and with no prefixes (nothing pinned): otherwise it returns nothing, and the
// caller uses the greedy.
#include <cstdint>
#include <optional>

#include "sim/ccs/cost_model.h"
#include "sim/ccs/plan.h"
#include "sim/ccs/problem.h"

namespace csl::ccs {

struct PartitionOptions {
  int rounds = 100;            // price updates of the partition
  double anchor_weight = 1;    // the start's weight in its cell's centre (points weigh 1)
  double step = 0.05;          // first price step, x the route-time gap in metres
  double step_decay = 0.98;    // per round
  double turn_weight = 1;      // the turns' price in the estimate (construction.cpp)
  std::int64_t route_evaluations = 1'000;  // per vehicle, for step 2 (a pass that starts ends)
};

// The construction's task orders, or nothing where it does not apply (above). Adds the
// cost evaluations of step 2 to *evaluations if given (the local searches' and the
// starts' steps; the one-vehicle greedy's own evaluations are not counted).
//
// Measured (docs/CCS.md, "A partition construction"): a better start than the greedy
// (534 s against 617 s at 100 x 10; 338 s against 340 s at 1,000 x 100: compact cells of
// points ~300 m apart cost about 1.7 times their straight length in Dubins turns), but
// the search from it is not consistently better (over 5 instances 0.5 % better at
// 100 x 10, worse at 1,000 x 100), so it is not the default.
[[nodiscard]] std::optional<TaskOrders> partition_construct(
    const Problem& problem, const CostModel& model, const PartitionOptions& options = {},
    std::int64_t* evaluations = nullptr);

}  // namespace csl::ccs
