// The greedy consensus (the paper's protocol, --allocator greedy) as the vehicle processes
// run it over DDS (docs/DDS.md): every agent has its own book of task definitions, which
// it reads at its own time, so an agent may adopt an epoch whose tasks it cannot cost yet
// (consensus_async_fleet.h). Its bids must not be made without them: a bid over the
// tasks it knows can win a stage the full greedy gives another agent.
#include <gtest/gtest.h>

#include <map>
#include <algorithm>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "consensus_async_fleet.h"
#include "agent_exchange.h"
#include "instances.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/protocol_agent.h"

namespace csl::ccs {
namespace {

using testing::exchange;
using testing::vehicle_round;

using Plans = std::map<std::string, std::vector<std::string>>;
using testing::AsyncFleet;

ProtocolOptions greedy(double margin) {
  ProtocolOptions o;
  o.allocator = AllocatorKind::Greedy;
  o.timeout_factor = 0;
  o.timeout_margin_seconds = margin;
  return o;
}

Plans plans_of(const std::vector<Claim>& claims) {
  Plans out;
  for (const Claim& c : claims) out[c.agent].push_back(c.task);
  return out;
}

Plans greedy_plans(std::vector<Agent> agents, const TaskBook& book, const CostModel& model) {
  std::vector<Task> tasks;
  for (const auto& [id, g] : book) tasks.push_back(Task{id, g});
  const Problem p = make_problem(std::move(agents), std::move(tasks));
  const Allocation a = greedy_allocate(p, model);
  Plans out;
  for (std::size_t i = 0; i < p.agents.size(); ++i) {
    for (const PlanStep& s : a.plans[i].steps) out[p.agents[i].id].push_back(p.tasks[s.task].id);
  }
  return out;
}

std::vector<std::string> ids(const TaskBook& book) {
  std::vector<std::string> out;
  for (const auto& [id, g] : book) out.push_back(id);
  return out;
}

// a at 0 and b at 10 km on the x axis; t000 at 5.5 km (a: 275 s, b: 225 s) and t001 at
// 14 km (b: 200 s). The greedy gives t001 to b (its least bid, 200 s), then t000 to a
// (275 s; b, from t001, 625 s). A b that knows only t000 bids 225 s on it and wins it,
// then t001 too (650 s from t000): a makespan of 650 s instead of 275 s.
struct TwoAgents {
  PointMassCostModel model;
  TaskBook full;
  TaskBook book_a, book_b;
  std::vector<Agent> agents{Agent{"a", sim::Pose{sim::Vec2(0, 0), 0}, 20, 100},
                            Agent{"b", sim::Pose{sim::Vec2(10000, 0), 0}, 20, 100}};
  std::shared_ptr<const Epoch> epoch = std::make_shared<const Epoch>(Epoch{0, {"a", "b"}, {}});
  std::unique_ptr<ProtocolAgent> a, b;
  explicit TwoAgents(double margin) {
    full["t000"] = testing::visit(5500, 0);
    full["t001"] = testing::visit(14000, 0);
    book_a = full;
    book_b["t000"] = full["t000"];
    a = std::make_unique<ProtocolAgent>(agents[0], book_a, model, greedy(margin), epoch, 0);
    b = std::make_unique<ProtocolAgent>(agents[1], book_b, model, greedy(margin), epoch, 0);
    a->set_tasks(ids(full), 0);  // b adopts a's epoch, of a task it has not read
  }
};

TEST(GreedyConsensusViews, ABidderThatLacksADefinitionBidsOnlyOnceItHasIt) {
  TwoAgents f(60);
  int round = 0;
  exchange(*f.a, *f.b, round, 10);
  EXPECT_EQ(f.b->epoch().tasks, ids(f.full));
  EXPECT_TRUE(f.a->claims().empty()) << "a stage was decided on a bid made without t001";
  EXPECT_FALSE(f.a->complete());
  EXPECT_FALSE(f.b->complete()) << "b, which cannot cost t001, took the epoch as allocated";
  f.book_b = f.full;  // b reads the Task_State
  f.b->set_tasks(ids(f.full), round);
  exchange(*f.a, *f.b, round, 10);
  ASSERT_TRUE(f.a->complete() && f.b->complete());
  const Plans want = greedy_plans(f.agents, f.full, f.model);
  EXPECT_EQ(want, (Plans{{"a", {"t000"}}, {"b", {"t001"}}}));
  EXPECT_EQ(plans_of(f.a->claims()), want);
  EXPECT_EQ(plans_of(f.b->claims()), want);
}

TEST(GreedyConsensusViews, ABidderThatNeverGetsADefinitionBidsOnWhatItKnowsAfterTheTimeout) {
  // The wait is bounded as a silent member is waited for (timeout_margin_seconds here):
  // after it b bids on the tasks it can cost, and the epoch is allocated, each task once.
  TwoAgents f(20);
  int round = 0;
  exchange(*f.a, *f.b, round, 15);
  EXPECT_TRUE(f.a->claims().empty());
  exchange(*f.a, *f.b, round, 15);
  ASSERT_TRUE(f.a->complete() && f.b->complete());
  EXPECT_EQ(plans_of(f.a->claims()), (Plans{{"b", {"t000"}}, {"a", {"t001"}}}));
  EXPECT_EQ(plans_of(f.b->claims()), plans_of(f.a->claims()));
}

bool claims_task(const ProtocolAgent& agent, const std::string& task) {
  return std::any_of(agent.claims().begin(), agent.claims().end(),
                     [&](const Claim& c) { return c.task == task; });
}

TEST(GreedyConsensusViews, NoStageIsDecidedWhileABiddersOpenTasksAreNotTheEpochs) {
  // a flies t000 (no longer open for a); b, nearer t000, has not heard that yet, so b's
  // epochs have t000. Each round a starts an epoch of its open tasks, and adopts b's
  // (the greater: b's tasks sort first) between two of its set_tasks. A bid of a's in
  // b's epoch would let b decide its stages: b would win t000 and fly it too. So a bids
  // only in an epoch of its own open tasks (as a plan consensus proposer proposes);
  // nothing is decided until b hears, then the greedy's plans of the rest.
  const PointMassCostModel model;
  TaskBook book;
  for (int i = 0; i < 4; ++i) book[testing::numbered('t', i)] = testing::visit(1000.0 * (i + 1), 0);
  const std::vector<std::string> all = ids(book);
  const std::vector<std::string> rest(all.begin() + 1, all.end());
  const auto epoch = std::make_shared<const Epoch>(Epoch{0, {"a", "b"}, {}});
  ProtocolAgent a(Agent{"a", sim::Pose{sim::Vec2(5000, 0), 0}, 20, 100}, book, model,
                  greedy(60), epoch, 0);
  ProtocolAgent b(Agent{"b", {}, 20, 100}, book, model, greedy(60), epoch, 0);
  a.set_started(sim::Pose{sim::Vec2(1000, 0), 0}, 200, false);
  std::optional<AgentMessage> from_a, from_b;
  int round = 0;
  for (; round < 20; ++round) {
    from_a = vehicle_round(a, rest, from_b, round);
    from_b = vehicle_round(b, all, from_a, round);
    EXPECT_FALSE(claims_task(b, "t000")) << "round " << round << ": b claimed t000, flown by a";
    EXPECT_FALSE(claims_task(a, "t000")) << "round " << round << ": a agreed on a claim of t000";
  }
  for (int k = 0; k < 20 && !(a.complete() && b.complete()); ++k, ++round) {  // b heard
    from_a = vehicle_round(a, rest, from_b, round);
    from_b = vehicle_round(b, rest, from_a, round);
  }
  ASSERT_TRUE(a.complete() && b.complete());
  EXPECT_EQ(a.epoch().tasks, rest);
  EXPECT_EQ(plans_of(a.claims()), plans_of(b.claims()));
  std::set<std::string> claimed;
  for (const Claim& c : a.claims()) claimed.insert(c.task);
  EXPECT_EQ(claimed, std::set<std::string>(rest.begin(), rest.end()));
}

TEST(GreedyConsensusViews, AgreesOnTheCentralGreedysPlansWithOwnBooksLossLastSampleOnlyAndNoLockStep) {
  // Three agents, each reading the Task_State up to 20 rounds after the others, 30 % loss,
  // jitter, one sample per sender, duplicates, older messages after newer ones, skipped
  // rounds: the plans agreed are greedy_allocate's, for a first batch and with more tasks,
  // over 200 seeds (without the wait for definitions, 9 of these checks failed).
  // The agents are at x = 0, 3 and 6 km. t005 is 1.4 km from a002 and 1.6 km from a001;
  // t006, of the second batch, 1 km from a002, which the greedy gives it first: a002
  // then is 2.4 km from t005, which goes to a001. A bid of a002's made without t006
  // wins t005.
  TaskBook first, all;
  for (int i = 0; i < 5; ++i) first[testing::numbered('t', i)] = testing::visit(1000.0 * i, 2000);
  first["t005"] = testing::visit(4600, 0);
  all = first;
  all["t006"] = testing::visit(7000, 0);
  all["t007"] = testing::visit(8000, 2000);
  all["t008"] = testing::visit(8000, -2000);
  const TaskBook second(std::next(all.begin(), 6), all.end());
  AsyncFleet::Options options;
  options.allocator = AllocatorKind::Greedy;
  std::vector<Agent> agents;
  for (int i = 0; i < options.agents; ++i) agents.push_back(AsyncFleet::agent(i));
  for (unsigned seed = 1; seed <= 200; ++seed) {
    AsyncFleet fleet(options, seed);
    fleet.run(20);  // they hear each other
    fleet.publish(first);
    for (int k = 0; k < 400 && !fleet.agreed_on(first); ++k) fleet.run(1);
    ASSERT_TRUE(fleet.agreed_on(first)) << "seed " << seed << "\n" << fleet.describe();
    EXPECT_EQ(fleet.plans(), greedy_plans(agents, first, fleet.model())) << "seed " << seed;
    fleet.publish(second);  // new tasks, read at different rounds
    for (int k = 0; k < 400 && !fleet.agreed_on(all); ++k) fleet.run(1);
    ASSERT_TRUE(fleet.agreed_on(all)) << "seed " << seed << "\n" << fleet.describe();
    EXPECT_EQ(fleet.plans(), greedy_plans(agents, all, fleet.model())) << "seed " << seed;
  }
}

}  // namespace
}  // namespace csl::ccs
