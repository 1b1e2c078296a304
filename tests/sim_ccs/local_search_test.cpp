#include "sim/ccs/local_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "instances.h"
#include "sim/ccs/ccs.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/exact.h"
#include "sim/ccs/exact_dubins.h"
#include "sim/ccs/fleet_optimum.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/lower_bound.h"

namespace csl::ccs {
namespace {

using testing::random_problem;
using testing::visit;

double ratio(const Allocation& a, const Allocation& b) {
  return objective(a).makespan / objective(b).makespan;
}

void expect_each_task_once(const Problem& p, const Allocation& a) {
  std::multiset<int> seen;
  for (const AgentPlan& plan : a.plans) {
    for (const PlanStep& s : plan.steps) seen.insert(s.task);
  }
  ASSERT_EQ(seen.size(), p.tasks.size());
  for (int t = 0; t < static_cast<int>(p.tasks.size()); ++t) EXPECT_EQ(seen.count(t), 1u);
}

TEST(LocalSearch, NeverALongerMakespanThanTheGreedyAndEveryTaskOnce) {
  const DubinsCostModel dubins;
  const PointMassCostModel point_mass;
  for (unsigned seed = 0; seed < 40; ++seed) {
    const Problem p = random_problem(3, 2 + static_cast<int>(seed % 12), seed);
    for (const CostModel* model : {static_cast<const CostModel*>(&dubins),
                                   static_cast<const CostModel*>(&point_mass)}) {
      const Allocation g = greedy_allocate(p, *model);
      const Allocation i = improved_allocate(p, *model);
      expect_each_task_once(p, i);
      // Never a longer makespan; with the total cost's tie-break never worse at all (the
      // longest plans' may pay metres for an equal makespan: local_search_tie_break_test).
      EXPECT_LE(objective(i).makespan, objective(g).makespan * (1 + kObjectiveEpsilon))
          << "seed " << seed;
      LocalSearchOptions by_cost;
      by_cost.tie_break = LocalSearchOptions::TieBreak::TotalCost;
      const Allocation c = improved_allocate(p, *model, {}, by_cost);
      expect_each_task_once(p, c);
      EXPECT_FALSE(better(objective(g), objective(c))) << "seed " << seed;
    }
  }
}

TEST(LocalSearch, Deterministic) {
  const DubinsCostModel model;
  const Problem p = random_problem(3, 10, 7);
  EXPECT_EQ(task_orders(improved_allocate(p, model)), task_orders(improved_allocate(p, model)));
}

TEST(LocalSearch, ImprovesABadStart) {
  // Everything on one agent, in a poor order: the search spreads and reorders it.
  const PointMassCostModel model;
  const Problem p = random_problem(3, 8, 3);
  Allocation start;
  start.plans.resize(3);
  for (int t = 7; t >= 0; --t) append_step(start.plans[0], p.agents[0], t, p.tasks[t], model);
  LocalSearchStats stats;
  const Allocation a = improve_allocation(p, model, start, {}, {}, &stats);
  expect_each_task_once(p, a);
  EXPECT_LT(objective(a).makespan, 0.7 * objective(start).makespan);
  EXPECT_GT(stats.moves, 0);
  EXPECT_GT(stats.evaluations, 0);
}

TEST(LocalSearch, PinnedStepsStayFirst) {
  const DubinsCostModel model;
  const Problem p = random_problem(3, 9, 11);
  const TaskOrders prefixes = {{8}, {}, {0, 1}};
  const Allocation a = improved_allocate(p, model, prefixes);
  expect_each_task_once(p, a);
  ASSERT_GE(a.plans[0].steps.size(), 1u);
  EXPECT_EQ(a.plans[0].steps[0].task, 8);
  ASSERT_GE(a.plans[2].steps.size(), 2u);
  EXPECT_EQ(a.plans[2].steps[0].task, 0);
  EXPECT_EQ(a.plans[2].steps[1].task, 1);
}

TEST(LocalSearch, TrackTaskStaysLast) {
  const DubinsCostModel model;
  std::vector<Task> tasks;
  for (int i = 0; i < 6; ++i) tasks.push_back(Task{testing::numbered('t', i), visit(1000.0 * i, 500)});
  sim::TaskGeometry loiter = visit(2500, 2500);
  loiter.kind = ir::PrimitiveKind::LoiterPoint;
  tasks.push_back(Task{"z-loiter", loiter});
  Problem p = make_problem({Agent{"a", sim::Pose{}, 20, 100}, Agent{"b", sim::Pose{sim::Vec2(5000, 0), 0}, 20, 100}},
                           std::move(tasks));
  const Allocation a = improved_allocate(p, model);
  for (const AgentPlan& plan : a.plans) {
    for (std::size_t k = 0; k + 1 < plan.steps.size(); ++k) {
      EXPECT_FALSE(never_ends(p.tasks[plan.steps[k].task].geometry.kind));
    }
  }
  expect_each_task_once(p, a);
}

TEST(LocalSearch, EmptyAndTrivialProblems) {
  const DubinsCostModel model;
  const Problem none = make_problem({Agent{"a", sim::Pose{}, 20, 100}}, {});
  EXPECT_EQ(improved_allocate(none, model).plans.size(), 1u);
  const Problem one = random_problem(1, 5, 2);
  expect_each_task_once(one, improved_allocate(one, model));
  const Problem no_agents = make_problem({}, {Task{"t", visit(1, 1)}});
  EXPECT_TRUE(improved_allocate(no_agents, model).plans.empty());
}

// The targets, on the experiment's kind of batch (3 vehicles, 2-10 visit points in
// 10 km x 10 km): mean ratio to the exact optimum <= 1.02, worst <= 1.10.
TEST(LocalSearch, NearTheExactOptimum) {
  const PointMassCostModel point_mass;
  const HeadingGridDubinsCostModel grid(8);
  double sum_pm = 0, worst_pm = 0, sum_grid = 0, worst_grid = 0;
  int n = 0;
  for (unsigned seed = 100; seed < 140; ++seed) {
    const Problem p = random_problem(3, 2 + static_cast<int>(seed % 9), seed);
    const auto pm = exact_point_mass(p);
    const auto dub = exact_dubins(p, 8);
    ASSERT_TRUE(pm && dub);
    const double r_pm = ratio(improved_allocate(p, point_mass), *pm);
    const double r_grid = ratio(improved_allocate(p, grid), *dub);
    EXPECT_GE(r_pm, 1 - 1e-9);
    EXPECT_GE(r_grid, 1 - 1e-9);
    sum_pm += r_pm;
    sum_grid += r_grid;
    worst_pm = std::max(worst_pm, r_pm);
    worst_grid = std::max(worst_grid, r_grid);
    ++n;
  }
  EXPECT_LE(sum_pm / n, 1.02);
  EXPECT_LE(worst_pm, 1.10);
  EXPECT_LE(sum_grid / n, 1.02);
  EXPECT_LE(worst_grid, 1.10);
}

// The Ccs facade with CcsOptions::allocator = Improved: every task planned, the plans'
// makespan never above the greedy facade's on the same input.
TEST(LocalSearch, CcsFacadeOption) {
  const sim::LocalFrame frame(37.0, -122.0);
  ir::TaskState state{"publisher", 0, {}};
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> offset(-0.045, 0.045);  // about 10 km square
  for (int i = 0; i < 9; ++i) {
    ir::TaskRecord r;
    r.id = testing::numbered('t', i);
    r.mission = "m" + r.id;
    ast::Primitive prim;
    prim.behavior = ir::Behavior::Travel;
    prim.dimension = 0;
    prim.points.push_back(ast::Point{37.0 + offset(rng), -122.0 + offset(rng), std::nullopt, {}});
    r.definition = prim;
    state.tasks.push_back(r);
  }
  auto makespan = [&](AllocatorKind kind) {
    CcsOptions options;
    options.allocator = kind;
    Ccs ccs(frame, nullptr, options);
    ccs.publish(state);
    ccs.heartbeat(0, AgentStatus{"uav1", {sim::Vec2(-3000, 2000), 0.3}, 20, 100, {}});
    ccs.heartbeat(0, AgentStatus{"uav2", {sim::Vec2(4000, -1000), 2.0}, 20, 100, {}});
    ccs.heartbeat(0, AgentStatus{"uav3", {sim::Vec2(0, -4000), 4.0}, 20, 100, {}});
    ccs.step(0);
    double worst = 0;
    std::size_t planned = 0;
    for (const auto& [agent, plan] : ccs.plans()) {
      planned += plan.size();
      if (!plan.empty()) worst = std::max(worst, plan.back().completion_time);
    }
    EXPECT_EQ(planned, state.tasks.size());
    EXPECT_EQ(ccs.take_task_updates().size(), state.tasks.size());
    return worst;
  };
  EXPECT_LE(makespan(AllocatorKind::Improved), makespan(AllocatorKind::Greedy) * (1 + 1e-9));
}

// Exact where it fits (docs/CCS.md): up to ExactFitOptions::max_tasks open tasks the
// improved allocator's makespan is the fleet-model optimum; beyond, the local search's.
TEST(BestAllocate, OnBatchesOfUpToTenTasksReachesTheFleetModelOptimum) {
  const DubinsCostModel model;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Problem p = random_problem(3, 6 + static_cast<int>(seed % 5), seed);
    const double best = objective(best_allocate(p, model)).makespan;
    const FleetOptimum optimum =
        fleet_optimum(p, model, objective(greedy_allocate(p, model)).makespan, 1'000'000'000);
    ASSERT_TRUE(optimum.proven);
    EXPECT_NEAR(best, optimum.makespan, 1e-9 * best) << seed;
  }
}

TEST(BestAllocate, AboveTheCutOverIsTheLocalSearch) {
  const DubinsCostModel model;
  const Problem p = random_problem(3, 11, 2);
  EXPECT_EQ(task_orders(best_allocate(p, model)), task_orders(improved_allocate(p, model)));
}

TEST(BestAllocate, KeepsPinnedStepsFirst) {
  const DubinsCostModel model;
  const Problem p = random_problem(3, 8, 5);
  const TaskOrders prefixes = {{7}, {}, {3}};
  const Allocation a = best_allocate(p, model, prefixes);
  ASSERT_FALSE(a.plans[0].steps.empty());
  ASSERT_FALSE(a.plans[2].steps.empty());
  EXPECT_EQ(a.plans[0].steps.front().task, 7);
  EXPECT_EQ(a.plans[2].steps.front().task, 3);
  std::set<int> seen;
  for (const AgentPlan& plan : a.plans) {
    for (const PlanStep& step : plan.steps) EXPECT_TRUE(seen.insert(step.task).second);
  }
  EXPECT_EQ(seen.size(), 8u);
}

TEST(LowerBound, NeverAboveTheFleetModelOptimumNorTheImprovedAllocation) {
  const DubinsCostModel model;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Problem small = random_problem(3, 7, seed);
    const FleetOptimum optimum = fleet_optimum(
        small, model, objective(greedy_allocate(small, model)).makespan, 1'000'000'000);
    ASSERT_TRUE(optimum.proven);
    EXPECT_LE(makespan_lower_bound(small), optimum.makespan) << seed;
    EXPECT_GT(makespan_lower_bound(small), 0) << seed;
    const Problem large = random_problem(4, 30, seed);
    EXPECT_LE(makespan_lower_bound(large), objective(best_allocate(large, model)).makespan);
  }
}

}  // namespace
}  // namespace csl::ccs
