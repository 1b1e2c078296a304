#pragma once
// A check shared by the constructions' tests (construction_test.cpp, giant_route_test.cpp).
#include <gtest/gtest.h>

#include <vector>

#include "sim/ccs/plan.h"
#include "sim/ccs/problem.h"

namespace csl::ccs::testing {

// Every task in exactly one order, every order of an agent of the problem.
inline void expect_every_task_once(const Problem& p, const TaskOrders& orders) {
  ASSERT_EQ(orders.size(), p.agents.size());
  std::vector<int> seen(p.tasks.size(), 0);
  for (const std::vector<int>& order : orders) {
    for (int t : order) {
      ASSERT_GE(t, 0);
      ASSERT_LT(t, static_cast<int>(p.tasks.size()));
      ++seen[t];
    }
  }
  for (std::size_t t = 0; t < seen.size(); ++t) EXPECT_EQ(seen[t], 1) << "task " << t;
}

}  // namespace csl::ccs::testing
