#include "sim/ccs/distributed.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <set>

#include "instances.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/network.h"
#include "sim/ccs/protocol_agent.h"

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

// Memory linear in the messages kept (docs/CCS.md, "Scale"): a broadcast is one object
// however many nodes receive it, and agents in one epoch hold one Epoch object.
TEST(SimNetwork, KeepsOneCopyOfABroadcastForAllItsRecipients) {
  SimNetwork network(NetworkOptions{1, 0, 0.0, 0.25, 1});
  for (const char* id : {"a", "b", "c", "d"}) network.attach(id);
  AgentMessage message;
  message.sender = "a";
  message.epoch = std::make_shared<const Epoch>(Epoch{0, {"a", "b", "c", "d"}, {"t1"}});
  network.broadcast(message, 0);
  EXPECT_TRUE(network.receive("b", 0).empty());  // latency 1
  const auto b = network.receive("b", 1), c = network.receive("c", 1), d = network.receive("d", 1);
  ASSERT_EQ(b.size(), 1u);
  ASSERT_EQ(c.size(), 1u);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(b[0].get(), c[0].get());
  EXPECT_EQ(c[0].get(), d[0].get());
  EXPECT_TRUE(network.receive("a", 1).empty());  // not to the sender
  EXPECT_TRUE(network.receive("b", 2).empty());  // received once
}

TEST(Distributed, AgentsThatAgreeOnAnEpochShareOneEpochObject) {
  const PointMassCostModel model;
  const Problem p = testing::random_problem(5, 10, 3);
  const TaskBook book = book_of(p);
  Epoch epoch;
  for (const Agent& a : p.agents) epoch.members.push_back(a.id);
  std::sort(epoch.members.begin(), epoch.members.end());
  for (const auto& [id, geometry] : book) epoch.tasks.push_back(id);
  SimNetwork network(NetworkOptions{1, 0, 0.0, 0.25, 1});
  std::vector<std::unique_ptr<ProtocolAgent>> agents;
  for (const Agent& a : p.agents) {  // each starts with its own copy of the epoch
    network.attach(a.id);
    agents.push_back(std::make_unique<ProtocolAgent>(a, book, model, ProtocolOptions{}, epoch, 0.0));
  }
  for (int round = 0; round < 30; ++round) {
    const double t = round * 0.25;
    for (auto& a : agents) {
      for (const auto& m : network.receive(a->id(), round)) a->receive(*m, t);
      a->update(t);
    }
    for (auto& a : agents) network.broadcast(a->message(t), round);
  }
  std::set<const Epoch*> objects;
  for (const auto& a : agents) {
    objects.insert(&a->epoch());
    EXPECT_EQ(a->claims().size(), 10u);
  }
  EXPECT_EQ(objects.size(), 1u);
}

}  // namespace
}  // namespace csl::ccs
