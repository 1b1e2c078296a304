#include "sim/ccs/replan.h"

#include <gtest/gtest.h>

#include "instances.h"
#include "sim/ccs/greedy.h"

namespace csl::ccs {
namespace {

using testing::visit;

Problem two_agents(double bx) {
  return make_problem(
      {Agent{"a", {sim::Vec2(0, 0), 0}, 10, 50}, Agent{"b", {sim::Vec2(bx, 0), 0}, 10, 50}},
      {Task{"t1", visit(0, 1000)}, Task{"t2", visit(2000, 1000)}});
}

TEST(Replan, NoPlansIsTheGreedy) {
  const Problem p = two_agents(2000);
  const ReplanResult r = replan(p, PointMassCostModel{}, {}, {});
  EXPECT_EQ(task_orders(r.allocation), task_orders(greedy_allocate(p, PointMassCostModel{})));
}

TEST(Replan, KeepsThePlansWhenTheGainIsWithinTheMargin) {
  // a holds both tasks; b sits almost on a: moving t2 to b gains little.
  const Problem p = two_agents(0);
  const ReplanResult r =
      replan(p, PointMassCostModel{}, {{0, 1}, {}}, {false, false}, HysteresisOptions{0.05, 1000});
  EXPECT_FALSE(r.replaced);
  EXPECT_EQ(task_orders(r.allocation), (TaskOrders{{0, 1}, {}}));
}

TEST(Replan, ReplacesWhenTheGainIsLarge) {
  const Problem p = two_agents(2000);
  const ReplanResult r = replan(p, PointMassCostModel{}, {{1, 0}, {}}, {false, false});
  EXPECT_TRUE(r.replaced);
  EXPECT_EQ(task_orders(r.allocation), (TaskOrders{{0}, {1}}));
  EXPECT_LT(r.challenger.makespan, r.incumbent.makespan);
}

TEST(Replan, NeverTakesAStartedStep) {
  // a is flying t2 (far), b is next to t2: t2 stays with a, t1 is re-planned.
  const Problem p = two_agents(2000);
  const ReplanResult r = replan(p, PointMassCostModel{}, {{1, 0}, {}}, {true, false});
  ASSERT_FALSE(r.allocation.plans[0].steps.empty());
  EXPECT_EQ(r.allocation.plans[0].steps[0].task, 1);
}

TEST(Replan, NewAndOrphanedTasksAreAppended) {
  const Problem p = two_agents(2000);
  const ReplanResult r = replan(p, PointMassCostModel{}, {{0}, {}}, {true, false},
                                HysteresisOptions{0.05, 1e9});
  EXPECT_FALSE(r.replaced);
  EXPECT_EQ(task_orders(r.allocation), (TaskOrders{{0}, {1}}));
}

TEST(Replan, StableUnderSmallMotion) {
  // Re-planning every second as agents creep along their first step moves no task.
  Problem p = testing::random_problem(3, 12, 5);
  const PointMassCostModel model;
  TaskOrders orders = task_orders(greedy_allocate(p, model));
  for (int tick = 0; tick < 20; ++tick) {
    for (std::size_t a = 0; a < p.agents.size(); ++a) {
      if (orders[a].empty()) continue;
      const sim::Vec2 goal = p.tasks[orders[a][0]].geometry.points[0];
      p.agents[a].pose.position += (goal - p.agents[a].pose.position).normalized() * 20.0;
    }
    const ReplanResult r = replan(p, model, orders, std::vector<bool>(3, true));
    EXPECT_FALSE(r.replaced) << tick;
    orders = task_orders(r.allocation);
  }
}

}  // namespace
}  // namespace csl::ccs
