// The Dubins cost models and the exact Dubins solver (need csl_sim_geometry).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "instances.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/exact_dubins.h"
#include "sim/ccs/greedy.h"
#include "sim/geometry/dubins.h"

namespace csl::ccs {
namespace {

TEST(DubinsCostModel, IsTaskCost) {
  const Agent a{"a", {sim::Vec2(0, 0), 0}, 20, 100};
  const sim::TaskGeometry g = testing::visit(0, 1000);
  const StepCost s = DubinsCostModel{}.append(a, a.pose, g);
  EXPECT_NEAR(s.cost, sim::task_cost(g, a.pose, 100).total(), 1e-9);
  EXPECT_GT(s.cost, 1000);  // it must turn left first
  EXPECT_NEAR((s.end.position - sim::Vec2(0, 1000)).norm(), 0, 1e-6);
}

TEST(HeadingGridDubinsCostModel, NeverBelowTheFreeHeading) {
  const Agent a{"a", {sim::Vec2(0, 0), 1}, 20, 100};
  for (int i = 0; i < 20; ++i) {
    const sim::TaskGeometry g = testing::visit(300.0 * i - 2000, 150.0 * i);
    EXPECT_GE(HeadingGridDubinsCostModel(8).append(a, a.pose, g).cost + 1e-9,
              DubinsCostModel{}.append(a, a.pose, g).cost);
  }
}

// Brute force over the discretisation: every owner, order and heading assignment.
double brute_force_makespan(const Problem& p, int h) {
  const int n = static_cast<int>(p.tasks.size());
  const int m = static_cast<int>(p.agents.size());
  double best = 1e300;
  std::vector<int> owner(n, 0);
  for (;;) {
    double makespan = 0;
    for (int a = 0; a < m; ++a) {
      std::vector<int> mine;
      for (int t = 0; t < n; ++t) if (owner[t] == a) mine.push_back(t);
      double best_cost = mine.empty() ? 0 : 1e300;
      if (!mine.empty()) {
        do {
          const int k = static_cast<int>(mine.size()) - 1;  // headings of all but the last
          int combos = 1;
          for (int i = 0; i < k; ++i) combos *= h;
          for (int c = 0; c < combos; ++c) {
            sim::Pose at = p.agents[a].pose;
            double cost = 0;
            int code = c;
            for (int i = 0; i < k; ++i) {
              const sim::Pose to{p.tasks[mine[i]].geometry.points[0], 2 * M_PI * (code % h) / h};
              code /= h;
              cost += sim::dubins_length(at, to, p.agents[a].turn_radius);
              at = to;
            }
            cost += sim::dubins_to_point(at, p.tasks[mine[k]].geometry.points[0],
                                         p.agents[a].turn_radius).length;
            best_cost = std::min(best_cost, cost);
          }
        } while (std::next_permutation(mine.begin(), mine.end()));
      }
      makespan = std::max(makespan, best_cost / p.agents[a].speed);
    }
    best = std::min(best, makespan);
    int i = 0;
    while (i < n && ++owner[i] == m) owner[i++] = 0;
    if (i == n) break;
  }
  return best;
}

TEST(ExactDubins, EqualsBruteForceOnTinyInstances) {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const Problem p = testing::random_problem(1 + static_cast<int>(seed % 2), 1 + static_cast<int>(seed % 4), seed, 2000);
    const auto exact = exact_dubins(p, 4);
    ASSERT_TRUE(exact);
    EXPECT_NEAR(objective(*exact).makespan, brute_force_makespan(p, 4), 1e-6) << seed;
  }
}

TEST(ExactDubins, TenTasksThreeAgentsWellUnderASecond) {
  const Problem p = testing::random_problem(3, 10, 1);
  for (int headings : {8, 16}) {
    const auto start = std::chrono::steady_clock::now();
    const auto exact = exact_dubins(p, headings);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_TRUE(exact);
    EXPECT_LT(s, 1.0) << headings;
  }
}

TEST(ExactDubins, OnlyVisitPoints) {
  Problem p = testing::random_problem(2, 3, 1);
  p.tasks[1].geometry.kind = ir::PrimitiveKind::VisitLine;
  p.tasks[1].geometry.points.push_back(sim::Vec2(0, 0));
  EXPECT_FALSE(exact_dubins(p));
}

RC_GTEST_PROP(ExactDubins, NeverWorseThanTheGreedyOnTheSameHeadings, ()) {
  const int agents = *rc::gen::inRange(1, 4);
  const int tasks = *rc::gen::inRange(0, 8);
  const auto seed = *rc::gen::arbitrary<unsigned>();
  const Problem p = testing::random_problem(agents, tasks, seed, 3000);
  const auto exact = exact_dubins(p, 8);
  RC_ASSERT(exact.has_value());
  const double g = objective(greedy_allocate(p, HeadingGridDubinsCostModel(8))).makespan;
  RC_ASSERT(objective(*exact).makespan <= g * (1 + 1e-9) + 1e-9);
}

TEST(Greedy, DubinsLazyBoundsEqualNaive) {
  const DubinsCostModel model;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    Problem p = testing::random_problem(1 + static_cast<int>(seed % 4), 25, seed, 3000);
    for (std::size_t t = 0; t < p.tasks.size(); t += 3) {  // some visit lines
      p.tasks[t].geometry.kind = ir::PrimitiveKind::VisitLine;
      p.tasks[t].geometry.points.push_back(p.tasks[t].geometry.points[0] + sim::Vec2(400, 300));
    }
    EXPECT_EQ(task_orders(greedy_allocate(p, model)), task_orders(testing::naive_greedy(p, model)))
        << seed;
  }
}

TEST(Greedy, DubinsPlansEveryTask) {
  const Problem p = testing::random_problem(5, 40, 3);
  const Allocation a = greedy_allocate(p, DubinsCostModel{});
  std::size_t n = 0;
  for (const AgentPlan& plan : a.plans) n += plan.steps.size();
  EXPECT_EQ(n, 40u);
}

}  // namespace
}  // namespace csl::ccs
