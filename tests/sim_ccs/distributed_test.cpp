#include "sim/ccs/distributed.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <set>

#include "instances.h"
#include "sim/ccs/fleet_optimum.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/local_search.h"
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

// The paper's protocol: a consensus on the greedy's steps.
ProtocolOptions greedy(double factor = 1.5, double margin = 5) {
  ProtocolOptions o;
  o.timeout_factor = factor;
  o.timeout_margin_seconds = margin;
  o.allocator = AllocatorKind::Greedy;
  return o;
}

// The default protocol: plan consensus on the improved allocator.
ProtocolOptions plans(double factor = 1.5, double margin = 5) {
  ProtocolOptions o;
  o.timeout_factor = factor;
  o.timeout_margin_seconds = margin;
  return o;
}

Objective objective_of(const DistributedCcs& run, const Problem& p, const CostModel& model) {
  TaskOrders orders(p.agents.size());
  const auto by_id = run.plans();
  for (std::size_t a = 0; a < p.agents.size(); ++a) {
    const auto it = by_id.find(p.agents[a].id);
    if (it == by_id.end()) continue;
    for (const std::string& id : it->second) {
      for (std::size_t t = 0; t < p.tasks.size(); ++t) {
        if (p.tasks[t].id == id) orders[a].push_back(static_cast<int>(t));
      }
    }
  }
  return objective(cost_orders(p, model, orders));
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
    DistributedCcs run(book_of(p), model, p.agents, greedy(), NetworkOptions{1, 0, 0.0, 0.25, seed});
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
    DistributedCcs run(book_of(p), model, p.agents, greedy(1.5, 60),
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
  DistributedCcs run(book_of(p), model, first, greedy(1.5, 5), NetworkOptions{});
  ASSERT_TRUE(run.run_until_converged(100));
  run.join(late);
  ASSERT_TRUE(run.run_until_converged(200));
  EXPECT_EQ(run.plans(), greedy_plans(p, model));  // the new epoch allocates afresh
}

TEST(Distributed, ASilentAgentLosesItsTasksAfterTheTimeout) {
  const PointMassCostModel model;
  const Problem p = testing::random_problem(3, 12, 4);
  DistributedCcs run(book_of(p), model, p.agents, greedy(0.01, 2), NetworkOptions{});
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
                     greedy(0.05, 10), NetworkOptions{2, 1, 0.3, 0.25, 9});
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
    agents.push_back(std::make_unique<ProtocolAgent>(a, book, model, greedy(), epoch, 0.0));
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

// Plan consensus (the default protocol).

TEST(PlanConsensus, WithoutLossAgreesWithinFourRoundsOnAnAllocationAsGoodAsTheImprovedOne) {
  const PointMassCostModel model;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Problem p = testing::random_problem(2 + static_cast<int>(seed % 4), 15, seed);
    DistributedCcs run(book_of(p), model, p.agents, plans(), NetworkOptions{1, 0, 0.0, 0.25, seed});
    ASSERT_TRUE(run.run_until_converged(4)) << seed;  // states, proposals, relay
    expect_each_task_once(run, 15);
    const Objective central = objective(best_allocate(p, model));
    EXPECT_FALSE(better(central, objective_of(run, p, model))) << seed;
  }
}

TEST(PlanConsensus, OnSmallInstancesFindsTheExactOptimum) {
  const PointMassCostModel model;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Problem p = testing::random_problem(3, 7, seed);
    DistributedCcs run(book_of(p), model, p.agents, plans(), NetworkOptions{1, 0, 0.0, 0.25, seed});
    ASSERT_TRUE(run.run_until_converged(10)) << seed;
    const double greedy_makespan = objective(greedy_allocate(p, model)).makespan;
    const FleetOptimum optimum = fleet_optimum(p, model, greedy_makespan);
    ASSERT_TRUE(optimum.proven);
    EXPECT_NEAR(objective_of(run, p, model).makespan, optimum.makespan, 1e-9 * optimum.makespan)
        << seed;
  }
}

TEST(PlanConsensus, ConvergesWithinFortyRoundsWithThirtyPercentLossAndJitter) {
  const PointMassCostModel model;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Problem p = testing::random_problem(4, 20, seed);
    DistributedCcs lossless(book_of(p), model, p.agents, plans(1.5, 60),
                            NetworkOptions{1, 0, 0.0, 0.25, seed});
    DistributedCcs run(book_of(p), model, p.agents, plans(1.5, 60),
                       NetworkOptions{1, 2, 0.3, 0.25, seed});
    ASSERT_TRUE(lossless.run_until_converged(40)) << seed;
    ASSERT_TRUE(run.run_until_converged(40)) << seed;
    expect_each_task_once(run, 20);
    EXPECT_EQ(run.plans(), lossless.plans()) << seed;  // loss delays, never changes, the plan
    EXPECT_GT(run.network().lost(), 0u);
  }
}

TEST(PlanConsensus, AJoiningAgentIsPlannedForInANewEpoch) {
  const PointMassCostModel model;
  Problem p = testing::random_problem(3, 12, 3);
  const Agent late = p.agents.back();
  std::vector<Agent> first(p.agents.begin(), p.agents.end() - 1);
  DistributedCcs run(book_of(p), model, first, plans(), NetworkOptions{});
  ASSERT_TRUE(run.run_until_converged(40));
  EXPECT_FALSE(run.plans().contains(late.id));
  run.join(late);
  ASSERT_TRUE(run.run_until_converged(40));
  ASSERT_TRUE(run.plans().contains(late.id));
  expect_each_task_once(run, 12);
  EXPECT_FALSE(better(objective(best_allocate(p, model)), objective_of(run, p, model)));
}

TEST(PlanConsensus, ASilentAgentsTasksAreReallocatedAfterTheTimeout) {
  const PointMassCostModel model;
  const Problem p = testing::random_problem(3, 12, 4);
  DistributedCcs run(book_of(p), model, p.agents, plans(0.01, 2), NetworkOptions{});
  ASSERT_TRUE(run.run_until_converged(40));
  const std::string gone = p.agents[0].id;
  ASSERT_FALSE(run.plans().at(gone).empty());
  run.silence(gone);
  ASSERT_TRUE(run.run_until_converged(400));
  EXPECT_FALSE(run.plans().contains(gone));
  expect_each_task_once(run, 12);
}

TEST(PlanConsensus, ConvergesWithLossAndChurn) {
  const PointMassCostModel model;
  const Problem p = testing::random_problem(5, 25, 9);
  DistributedCcs run(book_of(p), model, {p.agents[0], p.agents[1], p.agents[2], p.agents[3]},
                     plans(0.05, 10), NetworkOptions{2, 1, 0.3, 0.25, 9});
  for (int i = 0; i < 30; ++i) run.run_round();
  run.join(p.agents[4]);
  for (int i = 0; i < 30; ++i) run.run_round();
  run.silence(p.agents[1].id);
  ASSERT_TRUE(run.run_until_converged(2000));
  expect_each_task_once(run, 25);
  EXPECT_FALSE(run.plans().contains(p.agents[1].id));
}

TEST(PlanConsensus, AStartedStepDelaysItsAgentsPlan) {
  // Two agents at one place; one is busy for 1000 s: the other takes every task.
  const PointMassCostModel model;
  TaskBook book;
  for (int i = 0; i < 4; ++i) book[testing::numbered('t', i)] = testing::visit(1000.0 * i, 0);
  std::vector<std::string> tasks;
  for (const auto& [id, g] : book) tasks.push_back(id);
  const auto epoch = std::make_shared<const Epoch>(Epoch{0, {"a", "b"}, tasks});
  ProtocolAgent a(Agent{"a", {}, 20, 100}, book, model, plans(), epoch, 0);
  ProtocolAgent b(Agent{"b", {}, 20, 100}, book, model, plans(), epoch, 0);
  a.set_started(sim::Pose{}, 1000, false);
  a.set_tasks({}, 0);  // a new epoch, taken with the started step
  b.set_tasks({}, 0);
  a.set_tasks(tasks, 0);
  b.set_tasks(tasks, 0);
  for (int round = 0; round < 10 && !(a.complete() && b.complete()); ++round) {
    const AgentMessage ma = a.message(round), mb = b.message(round);
    a.receive(mb, round);
    b.receive(ma, round);
    a.update(round);
    b.update(round);
  }
  ASSERT_TRUE(a.complete() && b.complete());
  ASSERT_EQ(a.decided(), b.decided());  // one proposal object, relayed
  for (const Claim& c : a.claims()) EXPECT_EQ(c.agent, "b") << c.task;
  EXPECT_EQ(a.claims().size(), 4u);
}

TEST(PlanConsensus, ATaskAddedWhileEveryMemberFliesATrackTaskStaysUnclaimedUntilOneIsFree) {
  // A track task (loiter, patrol) never ends and is not pre-empted: its agent takes
  // nothing more (docs/CCS.md). Both agree on no claim; once b is free, b takes it.
  const PointMassCostModel model;
  TaskBook book;
  book["t"] = testing::visit(1000, 0);
  const auto epoch = std::make_shared<const Epoch>(Epoch{0, {"a", "b"}, {}});
  ProtocolAgent a(Agent{"a", {}, 20, 100}, book, model, plans(), epoch, 0);
  ProtocolAgent b(Agent{"b", {}, 20, 100}, book, model, plans(), epoch, 0);
  a.set_started(sim::Pose{}, 0, true);
  b.set_started(sim::Pose{}, 0, true);
  a.set_tasks({"t"}, 0);
  b.set_tasks({"t"}, 0);
  int round = 0;
  const auto agree = [&] {
    for (int k = 0; k < 10 && !(a.complete() && b.complete()); ++k, ++round) {
      const AgentMessage ma = a.message(round), mb = b.message(round);
      a.receive(mb, round);
      b.receive(ma, round);
      a.update(round);
      b.update(round);
    }
  };
  agree();
  ASSERT_TRUE(a.complete() && b.complete());
  EXPECT_TRUE(a.claims().empty());
  EXPECT_TRUE(b.claims().empty());
  // b's track task ended (RPL): a new epoch of the same task, b starting free.
  b.clear_started();
  a.set_tasks({}, round);
  b.set_tasks({}, round);
  a.set_tasks({"t"}, round);
  b.set_tasks({"t"}, round);
  agree();
  ASSERT_TRUE(a.complete() && b.complete());
  ASSERT_EQ(a.claims().size(), 1u);
  EXPECT_EQ(a.claims()[0].agent, "b");
  EXPECT_EQ(b.claims().size(), 1u);
}

TEST(SimNetwork, LosesTheSameDeliveriesWhateverOrderNodesReceiveIn) {
  auto run = [](bool reversed) {
    SimNetwork network(NetworkOptions{1, 2, 0.3, 0.25, 7});
    const std::vector<std::string> nodes = {"a", "b", "c", "d", "e"};
    for (const std::string& n : nodes) network.attach(n);
    std::map<std::string, std::vector<std::string>> got;
    for (int round = 0; round < 20; ++round) {
      for (const std::string& n : nodes) {
        AgentMessage m;
        m.sender = n;
        m.send_time = round;
        m.epoch = std::make_shared<const Epoch>();
        network.broadcast(m, round);
      }
      std::vector<std::string> order = nodes;
      if (reversed) std::reverse(order.begin(), order.end());
      for (const std::string& n : order) {
        network.for_each_due(n, round, [&](const AgentMessage& m) {
          got[n].push_back(m.sender + std::to_string(static_cast<int>(m.send_time)));
        });
      }
    }
    return std::pair{got, network.lost()};
  };
  const auto forward = run(false), backward = run(true);
  EXPECT_EQ(forward, backward);
  EXPECT_GT(forward.second, 0u);
}

}  // namespace
}  // namespace csl::ccs
