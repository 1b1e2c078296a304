// The local search's tie-break (local_search.h, LocalSearchOptions::tie_break; docs/CCS.md,
// "Idle vehicles"): where two allocations have the same makespan, the longest plans'
// tie-break gives an idle vehicle work that the total cost would leave idle; Auto takes it
// above longest_plans_above tasks where they are spread out against the fleet's turns
// (tasks_spread_out), and the construction's Auto the better start there.
#include <gtest/gtest.h>

#include <vector>

#include "instances.h"
#include "sim/ccs/cost_model.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/local_search.h"

namespace csl::ccs {
namespace {

using testing::random_problem;
using testing::visit;
using TieBreak = LocalSearchOptions::TieBreak;
using Construction = LocalSearchOptions::Construction;

Agent agent(const char* id, double x, double y, double turn_radius = 150) {
  return Agent{id, sim::Pose{sim::Vec2(x, y), 0}, 20, turn_radius};
}

// Whether the tasks are spread out for vehicles that fly Dubins paths.
bool spread_for_dubins(const Problem& problem) {
  return tasks_spread_out(problem, DubinsCostModel{});
}

// Visit points along the x axis from `from`, `spacing` metres apart.
std::vector<Task> row(int count, double from, double spacing) {
  std::vector<Task> tasks;
  for (int i = 0; i < count; ++i) {
    tasks.push_back(Task{testing::numbered('t', i), visit(from + i * spacing, 0)});
  }
  return tasks;
}

TEST(TasksSpreadOut, WhenTheMedianTaskLiesFourTurnRadiiFromItsNearest) {
  EXPECT_TRUE(spread_for_dubins(make_problem({agent("a", 0, 0)}, row(5, 0, 600))));
  EXPECT_FALSE(spread_for_dubins(make_problem({agent("a", 0, 0)}, row(5, 0, 599))));
  // The fleet's largest radius counts.
  EXPECT_FALSE(spread_for_dubins(
      make_problem({agent("a", 0, 0, 100), agent("b", 0, 0, 200)}, row(5, 0, 600))));
  // The median, not the nearest pair: one close pair among spread tasks.
  std::vector<Task> tasks = row(5, 0, 1000);
  tasks.push_back(Task{"close", visit(10, 0)});
  EXPECT_TRUE(spread_for_dubins(make_problem({agent("a", 0, 0)}, tasks)));
}

TEST(TasksSpreadOut, NotWithALineOrSweepNorWithoutTwoTasksOrAVehicle) {
  std::vector<Task> tasks = row(5, 0, 1000);
  tasks[2].geometry.kind = ir::PrimitiveKind::VisitLine;
  tasks[2].geometry.points.push_back(sim::Vec2(2000, 500));
  EXPECT_FALSE(spread_for_dubins(make_problem({agent("a", 0, 0)}, tasks)));
  EXPECT_FALSE(spread_for_dubins(make_problem({agent("a", 0, 0)}, row(1, 0, 1000))));
  EXPECT_FALSE(spread_for_dubins(make_problem({}, row(5, 0, 1000))));
  // The 1,000 x 100 in the 10 km square lies about a turn radius apart, 100 x 10
  // there about 3 R; at the paper's density (each vehicle 100 km^2 / 3) about 6 R.
  EXPECT_FALSE(spread_for_dubins(random_problem(100, 1000, 1)));
  EXPECT_FALSE(spread_for_dubins(random_problem(10, 100, 1)));
  EXPECT_TRUE(spread_for_dubins(random_problem(10, 100, 1, 18'257)));
  EXPECT_TRUE(spread_for_dubins(random_problem(100, 1000, 1, 57'735)));
}

TEST(TasksSpreadOut, AlwaysForAPointMassWhichHasNoTurns) {
  const PointMassCostModel point_mass;
  EXPECT_TRUE(tasks_spread_out(make_problem({agent("a", 0, 0)}, row(5, 0, 10)), point_mass));
  EXPECT_TRUE(tasks_spread_out(random_problem(100, 1000, 1), point_mass));
  // Still only visit points, at least two of them and a vehicle.
  std::vector<Task> tasks = row(5, 0, 1000);
  tasks[2].geometry.kind = ir::PrimitiveKind::VisitLine;
  tasks[2].geometry.points.push_back(sim::Vec2(2000, 500));
  EXPECT_FALSE(tasks_spread_out(make_problem({agent("a", 0, 0)}, tasks), point_mass));
  EXPECT_FALSE(tasks_spread_out(make_problem({agent("a", 0, 0)}, row(1, 0, 1000)), point_mass));
  EXPECT_FALSE(tasks_spread_out(make_problem({}, row(5, 0, 1000)), point_mass));
}

// Vehicle a flies four points east of it, vehicle c sits idle 1 km north of the last one
// (a little east), and vehicle b's one far task sets the makespan (600 s) whatever the
// others do. Moving the last point from a to c costs 44 m more in all and leaves the
// makespan as it is. (make_problem orders tasks by id: the far one last, index 4.)
Problem idle_vehicle() {
  std::vector<Task> tasks = row(4, 1000, 1000);
  tasks.push_back(Task{"zfar", visit(10'000, 12'000)});
  return make_problem({agent("a", 0, 0), agent("b", 10'000, 0), agent("c", 4300, 1000)},
                      std::move(tasks));
}

TEST(LocalSearchTieBreak, TheLongestPlansGiveAnIdleVehicleWorkTheTotalCostLeavesIdle) {
  const Problem p = idle_vehicle();
  const PointMassCostModel model;
  const Allocation start = cost_orders(p, model, {{0, 1, 2, 3}, {4}, {}});
  LocalSearchOptions by_cost;
  by_cost.tie_break = TieBreak::TotalCost;
  LocalSearchOptions by_longest;
  by_longest.tie_break = TieBreak::LongestPlans;
  const Allocation kept = improve_allocation(p, model, start, {}, by_cost);
  const Allocation shared = improve_allocation(p, model, start, {}, by_longest);
  EXPECT_EQ(task_orders(kept), task_orders(start));  // nothing lowers the total cost
  EXPECT_NEAR(objective(shared).makespan, 600, 1e-6);
  EXPECT_FALSE(shared.plans[2].steps.empty());
  EXPECT_LT(shared.plans[0].completion_time(), start.plans[0].completion_time() - 1);
  EXPECT_LT(objective(kept).total_cost, objective(shared).total_cost);
  // Auto takes the longest plans' tie-break here above longest_plans_above tasks (the
  // points lie 1 km apart), and the total cost's on a batch of five by default.
  LocalSearchOptions automatic;
  automatic.longest_plans_above = 4;
  EXPECT_EQ(task_orders(improve_allocation(p, model, start, {}, automatic)), task_orders(shared));
  EXPECT_EQ(task_orders(improve_allocation(p, model, start, {})), task_orders(kept));
}

// A point mass's prices from a model whose vehicles turn on their agents' radii (the
// CostModel default): Auto reads the model's turns, not its prices.
using PointMassPricesWithTurns = testing::PricesOf<PointMassCostModel>;

TEST(LocalSearchTieBreak, AutoKeepsTheTotalCostWhereTasksLieWithinFourTurnRadii) {
  Problem p = idle_vehicle();
  for (Agent& a : p.agents) a.turn_radius = 300;  // 4 R = 1.2 km, above the 1 km spacing
  const PointMassPricesWithTurns model;
  const Allocation start = cost_orders(p, model, {{0, 1, 2, 3}, {4}, {}});
  LocalSearchOptions automatic;
  automatic.longest_plans_above = 4;
  EXPECT_EQ(task_orders(improve_allocation(p, model, start, {}, automatic)), task_orders(start));
}

TEST(LocalSearchTieBreak, EitherTieBreakIsNeverWorseThanItsStartByTheObjective) {
  const DubinsCostModel model;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Problem p = random_problem(5, 50, seed);
    const Allocation start = greedy_allocate(p, model);
    for (const TieBreak tie : {TieBreak::TotalCost, TieBreak::LongestPlans}) {
      LocalSearchOptions options;
      options.max_evaluations = 50'000;
      options.tie_break = tie;
      const Objective o = objective(improve_allocation(p, model, start, {}, options));
      EXPECT_LE(o.makespan, objective(start).makespan * (1 + 1e-9)) << seed;
    }
  }
}

TEST(ImprovedAllocateConstruction, ByDefaultStartsFromTheBetterStartWhereTasksAreSpreadOutForTheModelsTurns) {
  const DubinsCostModel model;
  LocalSearchOptions defaults;
  defaults.max_evaluations = 30'000;
  LocalSearchOptions greedy = defaults;
  greedy.construction = Construction::Greedy;
  LocalSearchOptions better = defaults;
  better.construction = Construction::Better;
  const Problem spread = random_problem(6, 60, 9, 20'000);  // ~1.3 km apart, 4 R = 600 m
  ASSERT_TRUE(spread_for_dubins(spread));
  EXPECT_EQ(task_orders(improved_allocate(spread, model, {}, defaults)),
            task_orders(improved_allocate(spread, model, {}, better)));
  const Problem near = random_problem(6, 60, 9, 1500);  // ~100 m apart
  ASSERT_FALSE(spread_for_dubins(near));
  EXPECT_EQ(task_orders(improved_allocate(near, model, {}, defaults)),
            task_orders(improved_allocate(near, model, {}, greedy)));
  // A point mass has no turns: the near tasks are spread out for it, and it starts from the
  // better start with the longest plans' tie-break.
  const PointMassCostModel point_mass;
  LocalSearchOptions greedy_total_cost = greedy;
  greedy_total_cost.tie_break = TieBreak::TotalCost;
  const TaskOrders by_default = task_orders(improved_allocate(near, point_mass, {}, defaults));
  EXPECT_EQ(by_default, task_orders(improved_allocate(near, point_mass, {}, better)));
  EXPECT_NE(by_default, task_orders(improved_allocate(near, point_mass, {}, greedy_total_cost)));
}

}  // namespace
}  // namespace csl::ccs
