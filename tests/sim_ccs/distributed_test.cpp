#include "sim/ccs/distributed.h"

#include <gtest/gtest.h>

#include <set>

#include "instances.h"
#include "sim/ccs/greedy.h"

namespace csl::ccs {
namespace {

TaskBook book_of(const Problem& p) {
  TaskBook book;
  for (const Task& t : p.tasks) book[t.id] = t.geometry;
  return book;
}

std::map<std::string, std::vector<std::string>> greedy_plans(const Problem& p,
                                                             const CostModel& model) {
  std::map<std::string, std::vector<std::string>> out;
  const Allocation a = greedy_allocate(p, model);
  for (std::size_t i = 0; i < p.agents.size(); ++i) {
    std::vector<std::string>& plan = out[p.agents[i].id];
    for (const PlanStep& s : a.plans[i].steps) plan.push_back(p.tasks[s.task].id);
  }
  return out;
}

void expect_each_task_once(const DistributedCcs& run, std::size_t tasks) {
  std::multiset<std::string> seen;
  for (const auto& [agent, plan] : run.plans()) seen.insert(plan.begin(), plan.end());
  EXPECT_EQ(seen.size(), tasks);
  EXPECT_EQ(std::set<std::string>(seen.begin(), seen.end()).size(), tasks);
}

TEST(Distributed, WithoutLossEqualsTheCentralisedGreedy) {
  const PointMassCostModel model;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Problem p = testing::random_problem(2 + static_cast<int>(seed % 4), 15, seed);
    DistributedCcs run(book_of(p), model, p.agents, {}, NetworkOptions{1, 0, 0.0, 0.25, seed});
    ASSERT_TRUE(run.run_until_converged(200)) << seed;
    EXPECT_EQ(run.plans(), greedy_plans(p, model)) << seed;
    EXPECT_LE(run.round(), 15 * 1 + 2);  // one stage per round-trip of latency 1
  }
}

TEST(Distributed, ConvergesWithThirtyPercentLoss) {
  const PointMassCostModel model;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Problem p = testing::random_problem(4, 20, seed);
    // Long timeouts: nobody is declared gone because of lost messages.
    DistributedCcs run(book_of(p), model, p.agents, ProtocolOptions{1.5, 60},
                       NetworkOptions{1, 2, 0.3, 0.25, seed});
    ASSERT_TRUE(run.run_until_converged(20 * 10)) << seed;  // bound: 10 rounds per task
    expect_each_task_once(run, 20);
    EXPECT_EQ(run.plans(), greedy_plans(p, model)) << seed;
    EXPECT_GT(run.network().lost(), 0u);
  }
}

TEST(Distributed, AJoiningAgentBids) {
  const PointMassCostModel model;
  Problem p = testing::random_problem(3, 12, 3);
  const Agent late = p.agents.back();
  std::vector<Agent> first(p.agents.begin(), p.agents.end() - 1);
  DistributedCcs run(book_of(p), model, first, ProtocolOptions{1.5, 5}, NetworkOptions{});
  ASSERT_TRUE(run.run_until_converged(100));
  run.join(late);
  ASSERT_TRUE(run.run_until_converged(200));
  EXPECT_EQ(run.plans(), greedy_plans(p, model));  // the new epoch allocates afresh
}

TEST(Distributed, ASilentAgentLosesItsTasksAfterTheTimeout) {
  const PointMassCostModel model;
  const Problem p = testing::random_problem(3, 12, 4);
  DistributedCcs run(book_of(p), model, p.agents, ProtocolOptions{0.01, 2}, NetworkOptions{});
  ASSERT_TRUE(run.run_until_converged(100));
  const std::string gone = p.agents[0].id;
  ASSERT_FALSE(run.plans().at(gone).empty());
  run.silence(gone);
  ASSERT_TRUE(run.run_until_converged(400));
  EXPECT_FALSE(run.plans().contains(gone));
  expect_each_task_once(run, 12);
  const Problem rest = make_problem({p.agents[1], p.agents[2]}, p.tasks);
  EXPECT_EQ(run.plans(), greedy_plans(rest, model));
}

TEST(Distributed, ConvergesWithLossAndChurn) {
  const PointMassCostModel model;
  const Problem p = testing::random_problem(5, 25, 9);
  DistributedCcs run(book_of(p), model, {p.agents[0], p.agents[1], p.agents[2], p.agents[3]},
                     ProtocolOptions{0.05, 10}, NetworkOptions{2, 1, 0.3, 0.25, 9});
  for (int i = 0; i < 30; ++i) run.run_round();
  run.join(p.agents[4]);
  for (int i = 0; i < 30; ++i) run.run_round();
  run.silence(p.agents[1].id);
  ASSERT_TRUE(run.run_until_converged(2000));
  expect_each_task_once(run, 25);
  EXPECT_FALSE(run.plans().contains(p.agents[1].id));
}

}  // namespace
}  // namespace csl::ccs
