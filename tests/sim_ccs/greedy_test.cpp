#include "sim/ccs/greedy.h"

#include <gtest/gtest.h>

#include "instances.h"

namespace csl::ccs {
namespace {

using testing::naive_greedy;
using testing::random_problem;
using testing::visit;

TEST(Greedy, EachAgentTakesTheTaskNearIt) {
  const Problem p = make_problem(
      {Agent{"b", {sim::Vec2(1000, 0), 0}, 10, 50}, Agent{"a", {sim::Vec2(0, 0), 0}, 10, 50}},
      {Task{"x", visit(0, 100)}, Task{"y", visit(1000, 100)}});
  const Allocation a = greedy_allocate(p, PointMassCostModel{});
  ASSERT_EQ(a.plans.size(), 2u);
  ASSERT_EQ(a.plans[0].steps.size(), 1u);  // agent "a"
  EXPECT_EQ(p.tasks[a.plans[0].steps[0].task].id, "x");
  EXPECT_EQ(p.tasks[a.plans[1].steps[0].task].id, "y");
  EXPECT_DOUBLE_EQ(a.plans[0].steps[0].cost, 100);
  EXPECT_DOUBLE_EQ(a.plans[0].steps[0].completion_time, 10);
  EXPECT_DOUBLE_EQ(objective(a).makespan, 10);
  EXPECT_DOUBLE_EQ(objective(a).total_cost, 200);
}

TEST(Greedy, TiesGoToTheLowerAgentIdThenTaskId) {
  const Problem p = make_problem(
      {Agent{"b", {sim::Vec2(0, 0), 0}, 10, 50}, Agent{"a", {sim::Vec2(0, 0), 0}, 10, 50}},
      {Task{"t2", visit(0, 100)}, Task{"t1", visit(0, -100)}});
  const Allocation a = greedy_allocate(p, PointMassCostModel{});
  EXPECT_EQ(p.tasks[a.plans[0].steps[0].task].id, "t1");  // a gets t1 first
  EXPECT_EQ(p.tasks[a.plans[1].steps[0].task].id, "t2");  // then b (a would finish later)
}

TEST(Greedy, MinimisesCompletionTimeNotDistance) {
  // One fast agent far away beats a slow one nearby.
  const Problem p = make_problem(
      {Agent{"slow", {sim::Vec2(0, 0), 0}, 1, 50}, Agent{"fast", {sim::Vec2(0, 500), 0}, 100, 50}},
      {Task{"t", visit(0, 50)}});
  const Allocation a = greedy_allocate(p, PointMassCostModel{});
  EXPECT_EQ(a.plans[0].steps.size(), 1u);  // "fast" sorts first
  EXPECT_TRUE(a.plans[1].steps.empty());
}

TEST(Greedy, ATrackTaskClosesThePlan) {
  sim::TaskGeometry loiter = visit(0, 10);
  loiter.kind = ir::PrimitiveKind::LoiterPoint;
  const Problem p = make_problem({Agent{"a", {sim::Vec2(0, 0), 0}, 10, 50}},
                                 {Task{"l", loiter}, Task{"v", visit(0, 1000)}});
  const Allocation a = greedy_allocate(p, PointMassCostModel{});
  ASSERT_EQ(a.plans[0].steps.size(), 1u);
  EXPECT_TRUE(a.plans[0].closed);
}

TEST(Greedy, KeepsPrefixesFirst) {
  const Problem p = random_problem(2, 6, 7);
  const Allocation a = greedy_allocate(p, PointMassCostModel{}, {{5}, {}});
  ASSERT_FALSE(a.plans[0].steps.empty());
  EXPECT_EQ(a.plans[0].steps[0].task, 5);
  std::size_t n = 0;
  for (const AgentPlan& plan : a.plans) n += plan.steps.size();
  EXPECT_EQ(n, 6u);
}

TEST(Greedy, IncrementalEqualsNaive) {
  const PointMassCostModel model;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const Problem p = random_problem(1 + static_cast<int>(seed % 5), static_cast<int>(seed * 3 % 40), seed);
    EXPECT_EQ(task_orders(greedy_allocate(p, model)), task_orders(naive_greedy(p, model))) << seed;
  }
}

}  // namespace
}  // namespace csl::ccs
