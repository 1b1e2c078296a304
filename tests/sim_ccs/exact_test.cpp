#include "sim/ccs/exact.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <chrono>
#include <numeric>

#include "instances.h"
#include "sim/ccs/greedy.h"

namespace csl::ccs {
namespace {

// Every assignment of tasks to agents and every order: the least (makespan, total cost).
Objective brute_force(const Problem& p, const CostModel& model) {
  const int n = static_cast<int>(p.tasks.size());
  const int m = static_cast<int>(p.agents.size());
  Objective best{1e300, 1e300};
  std::vector<int> owner(n, 0);
  for (;;) {
    // For each agent, the best order of its tasks.
    Objective o;
    for (int a = 0; a < m; ++a) {
      std::vector<int> mine;
      for (int t = 0; t < n; ++t) if (owner[t] == a) mine.push_back(t);
      double best_cost = 1e300;
      do {
        const Allocation one = cost_orders(p, model, [&] {
          TaskOrders orders(m);
          orders[a] = mine;
          return orders;
        }());
        best_cost = std::min(best_cost, one.plans[a].total_cost());
      } while (std::next_permutation(mine.begin(), mine.end()));
      o.makespan = std::max(o.makespan, best_cost / p.agents[a].speed);
      o.total_cost += best_cost;
    }
    if (better(o, best)) best = o;
    int i = 0;
    while (i < n && ++owner[i] == m) owner[i++] = 0;
    if (i == n) break;
  }
  return best;
}

TEST(ExactPointMass, EqualsBruteForceOnTinyInstances) {
  const PointMassCostModel model;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Problem p = testing::random_problem(1 + static_cast<int>(seed % 3), 1 + static_cast<int>(seed % 6), seed);
    const auto exact = exact_point_mass(p);
    ASSERT_TRUE(exact);
    const Objective e = objective(*exact);
    const Objective b = brute_force(p, model);
    EXPECT_NEAR(e.makespan, b.makespan, 1e-6) << seed;
    EXPECT_NEAR(e.total_cost, b.total_cost, 1e-6) << seed;
  }
}

TEST(ExactPointMass, PlansEveryTaskOnce) {
  const Problem p = testing::random_problem(3, 10, 42);
  const auto exact = exact_point_mass(p);
  ASSERT_TRUE(exact);
  std::vector<int> all;
  for (const auto& order : task_orders(*exact)) all.insert(all.end(), order.begin(), order.end());
  std::sort(all.begin(), all.end());
  std::vector<int> expected(10);
  std::iota(expected.begin(), expected.end(), 0);
  EXPECT_EQ(all, expected);
}

TEST(ExactPointMass, TenTasksThreeAgentsWellUnderASecond) {
  const Problem p = testing::random_problem(3, 10, 1);
  const auto start = std::chrono::steady_clock::now();
  const auto exact = exact_point_mass(p);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(exact);
  EXPECT_LT(seconds, 0.5);
}

TEST(ExactPointMass, RefusesTrackTasksAndLargeProblems) {
  Problem p = testing::random_problem(2, 3, 1);
  p.tasks[0].geometry.kind = ir::PrimitiveKind::LoiterPoint;
  EXPECT_FALSE(exact_point_mass(p));
  EXPECT_FALSE(exact_point_mass(testing::random_problem(2, kExactMaxTasks + 1, 1)));
}

RC_GTEST_PROP(ExactPointMass, NeverWorseThanTheGreedy, ()) {
  const int agents = *rc::gen::inRange(1, 4);
  const int tasks = *rc::gen::inRange(0, 9);
  const auto seed = *rc::gen::arbitrary<unsigned>();
  const Problem p = testing::random_problem(agents, tasks, seed);
  const auto exact = exact_point_mass(p);
  RC_ASSERT(exact.has_value());
  const Objective e = objective(*exact);
  const Objective g = objective(greedy_allocate(p, PointMassCostModel{}));
  RC_ASSERT(e.makespan <= g.makespan * (1 + 1e-9) + 1e-9);
}

}  // namespace
}  // namespace csl::ccs
