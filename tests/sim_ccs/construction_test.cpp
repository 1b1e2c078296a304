// The partition construction (sim/ccs/construction.h; docs/CCS.md, "A partition
// construction"): a complete, valid, deterministic start, where it applies, and the
// improved allocator's choice of start.
#include <gtest/gtest.h>

#include <algorithm>

#include "instances.h"
#include "task_orders_check.h"
#include "sim/ccs/construction.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/local_search.h"

namespace csl::ccs {
namespace {

using testing::expect_every_task_once;
using testing::random_problem;
using testing::visit;
using Construction = LocalSearchOptions::Construction;

TEST(PartitionConstruction, GivesEveryTaskToExactlyOneVehicle) {
  const DubinsCostModel model;
  for (const auto& [agents, tasks] : {std::pair{10, 100}, {3, 7}, {7, 3}, {1, 20}}) {
    const Problem p = random_problem(agents, tasks, 4);
    const std::optional<TaskOrders> orders = partition_construct(p, model);
    ASSERT_TRUE(orders) << agents << " x " << tasks;
    expect_every_task_once(p, *orders);
  }
}

TEST(PartitionConstruction, UsesTheFleetRatherThanTheNearestVehicleAlone) {
  // Ten vehicles, a hundred points: the price balancing spreads the work, so no vehicle
  // flies more than twice the mean plan and every vehicle has something to do.
  const DubinsCostModel model;
  const Problem p = random_problem(10, 100, 6);
  const Allocation a = cost_orders(p, model, *partition_construct(p, model));
  double mean = 0, longest = 0;
  for (const AgentPlan& plan : a.plans) {
    EXPECT_FALSE(plan.steps.empty());
    mean += plan.completion_time() / static_cast<double>(a.plans.size());
    longest = std::max(longest, plan.completion_time());
  }
  EXPECT_LT(longest, 2 * mean);
}

TEST(PartitionConstruction, IsDeterministic) {
  const DubinsCostModel model;
  const Problem p = random_problem(8, 90, 7);
  EXPECT_EQ(partition_construct(p, model), partition_construct(p, model));
}

TEST(PartitionConstruction, DoesNotApplyWithoutVehiclesOrToATaskThatIsNotAVisitPoint) {
  const DubinsCostModel model;
  Problem p = random_problem(3, 10, 8);
  p.tasks[4].geometry.kind = ir::PrimitiveKind::VisitLine;
  p.tasks[4].geometry.points.push_back(sim::Vec2(0, 0));
  EXPECT_FALSE(partition_construct(p, model));
  EXPECT_FALSE(partition_construct(Problem{{}, random_problem(1, 5, 8).tasks}, model));
}

TEST(ImprovedAllocateConstruction, FromTheBetterStartIsNoWorseThanEitherStart) {
  const DubinsCostModel model;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Problem p = random_problem(10, 100, seed);
    LocalSearchOptions options;
    options.max_evaluations = 30'000;
    options.construction = Construction::Better;
    const double result = objective(improved_allocate(p, model, {}, options)).makespan;
    const double greedy = objective(greedy_allocate(p, model)).makespan;
    const double partition =
        objective(cost_orders(p, model, *partition_construct(p, model))).makespan;
    EXPECT_LE(result, greedy * (1 + kObjectiveEpsilon)) << "seed " << seed;
    EXPECT_LE(result, partition * (1 + kObjectiveEpsilon)) << "seed " << seed;
  }
}

TEST(ImprovedAllocateConstruction, PartitionIsAValidCompleteAllocation) {
  const DubinsCostModel model;
  const Problem p = random_problem(10, 100, 10);
  LocalSearchOptions options;
  options.max_evaluations = 30'000;
  options.construction = Construction::Partition;
  const Allocation a = improved_allocate(p, model, {}, options);
  expect_every_task_once(p, task_orders(a));
  // Re-costed from the agents' poses, the plans are what the allocator reports.
  EXPECT_DOUBLE_EQ(objective(cost_orders(p, model, task_orders(a))).makespan,
                   objective(a).makespan);
  EXPECT_LE(objective(a).makespan,
            objective(cost_orders(p, model, *partition_construct(p, model))).makespan *
                (1 + kObjectiveEpsilon));
}

TEST(ImprovedAllocateConstruction, KeepsThePrefixesWithTheGreedyStart) {
  // With something pinned no construction applies (the partition, the giant route of
  // giant_route.h, the best of them): the greedy's start, as before.
  const DubinsCostModel model;
  const Problem p = random_problem(5, 50, 11);
  TaskOrders prefixes(p.agents.size());
  prefixes[2] = {7};
  LocalSearchOptions greedy;
  greedy.max_evaluations = 20'000;
  greedy.construction = Construction::Greedy;
  const TaskOrders from_greedy = task_orders(improved_allocate(p, model, prefixes, greedy));
  for (const Construction c : {Construction::Partition, Construction::Better,
                               Construction::GiantRoute, Construction::Best}) {
    LocalSearchOptions constructed = greedy;
    constructed.construction = c;
    const Allocation a = improved_allocate(p, model, prefixes, constructed);
    ASSERT_FALSE(a.plans[2].steps.empty());
    EXPECT_EQ(a.plans[2].steps.front().task, 7);
    EXPECT_EQ(task_orders(a), from_greedy) << "construction " << static_cast<int>(c);
  }
}

}  // namespace
}  // namespace csl::ccs
