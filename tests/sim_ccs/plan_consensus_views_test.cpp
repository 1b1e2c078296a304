// Plan consensus as the vehicle processes run it over DDS (docs/DDS.md): every agent has
// its own book of task definitions, the agents' rounds are not in lock-step, and a
// message may be lost, delayed, reordered or delivered twice (consensus_async_fleet.h).
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <set>

#include "consensus_async_fleet.h"
#include "agent_exchange.h"
#include "instances.h"
#include "sim/ccs/protocol_agent.h"

namespace csl::ccs {
namespace {

using testing::exchange;
using testing::vehicle_round;

using testing::AsyncFleet;

ProtocolOptions plans() { return ProtocolOptions{}; }

TaskBook four_tasks() {
  TaskBook book;
  for (int i = 0; i < 4; ++i) book[testing::numbered('t', i)] = testing::visit(1000.0 * (i + 1), 0);
  return book;
}

std::vector<std::string> ids(const TaskBook& book) {
  std::vector<std::string> out;
  for (const auto& [id, g] : book) out.push_back(id);
  return out;
}

std::set<std::string> claimed(const ProtocolAgent& agent) {
  std::set<std::string> out;
  for (const Claim& c : agent.claims()) out.insert(c.task);
  return out;
}

TEST(PlanConsensusViews, AProposerThatLacksATasksDefinitionProposesNothingUntilItHasIt) {
  // a has read the Task_State, b not yet: b adopts a's epoch (its tasks are ids only). A
  // proposal of b's would leave the tasks it cannot cost out, and with its makespan of 0
  // it would win: every agent would decide on a plan without those tasks, and the epoch,
  // whose tasks do not change, would never be planned again.
  const PointMassCostModel model;
  const TaskBook full = four_tasks();
  TaskBook book_a = full, book_b;
  const auto epoch = std::make_shared<const Epoch>(Epoch{0, {"a", "b"}, {}});
  ProtocolAgent a(Agent{"a", {}, 20, 100}, book_a, model, plans(), epoch, 0);
  ProtocolAgent b(Agent{"b", {}, 20, 100}, book_b, model, plans(), epoch, 0);
  a.set_tasks(ids(full), 0);
  int round = 0;
  exchange(a, b, round, 10);
  EXPECT_EQ(b.epoch().tasks, ids(full));
  EXPECT_FALSE(a.complete());
  EXPECT_FALSE(b.complete());
  book_b = full;  // b reads the Task_State
  b.set_tasks(ids(full), round);
  exchange(a, b, round, 10);
  ASSERT_TRUE(a.complete() && b.complete());
  const std::vector<std::string> all = ids(full);
  EXPECT_EQ(claimed(a), std::set<std::string>(all.begin(), all.end()));
  EXPECT_EQ(claimed(b), claimed(a));
}

TEST(PlanConsensusViews, NoPlanIsDecidedWhileAProposersOpenTasksAreNotTheEpochs) {
  // a flies t000 (no longer open for a); b has not heard that yet, so b's epochs have
  // t000. a adopts b's epoch (the greater) between two of its set_tasks: a proposal of
  // a's in it would plan t000 again, and b, holding both proposals, would decide a plan
  // in which t000 is flown twice or not at all. So a proposes only in an epoch of its own
  // open tasks; nothing is decided until b hears, then the plan of the rest.
  const PointMassCostModel model;
  const TaskBook book = four_tasks();
  const std::vector<std::string> all = ids(book);
  const std::vector<std::string> rest(all.begin() + 1, all.end());
  const auto epoch = std::make_shared<const Epoch>(Epoch{0, {"a", "b"}, {}});
  ProtocolAgent a(Agent{"a", {}, 20, 100}, book, model, plans(), epoch, 0);
  ProtocolAgent b(Agent{"b", {}, 20, 100}, book, model, plans(), epoch, 0);
  a.set_started(sim::Pose{}, 50, false);
  std::optional<AgentMessage> from_a, from_b;
  int round = 0;
  for (; round < 20; ++round) {
    from_a = vehicle_round(a, rest, from_b, round);
    from_b = vehicle_round(b, all, from_a, round);
    EXPECT_FALSE(b.complete() && !b.epoch().tasks.empty() && b.epoch().tasks != rest)
        << "round " << round << ": b decided an epoch of " << b.epoch().tasks.size() << " tasks";
  }
  for (int k = 0; k < 10 && !(a.complete() && b.complete()); ++k, ++round) {  // b heard
    from_a = vehicle_round(a, rest, from_b, round);
    from_b = vehicle_round(b, rest, from_a, round);
  }
  ASSERT_TRUE(a.complete() && b.complete());
  EXPECT_EQ(claimed(a), std::set<std::string>(rest.begin(), rest.end()));
  EXPECT_EQ(claimed(b), claimed(a));
}

TEST(PlanConsensusViews, AgreesOnEveryTaskOnceWithOwnBooksLossLastSampleOnlyReorderingAndNoLockStep) {
  TaskBook first, all;
  for (int i = 0; i < 6; ++i) first[testing::numbered('t', i)] = testing::visit(1000.0 * i, 2000);
  all = first;
  for (int i = 6; i < 9; ++i) all[testing::numbered('t', i)] = testing::visit(1000.0 * i, -2000);
  TaskBook second(std::next(all.begin(), 6), all.end());
  for (unsigned seed = 1; seed <= 20; ++seed) {
    AsyncFleet fleet(AsyncFleet::Options{}, seed);
    fleet.run(20);  // they hear each other
    fleet.publish(first);
    for (int k = 0; k < 200 && !fleet.agreed_on(first); ++k) fleet.run(1);
    ASSERT_TRUE(fleet.agreed_on(first)) << "seed " << seed << "\n" << fleet.describe();
    fleet.publish(second);  // new tasks, read at different rounds
    for (int k = 0; k < 200 && !fleet.agreed_on(all); ++k) fleet.run(1);
    EXPECT_TRUE(fleet.agreed_on(all)) << "seed " << seed << "\n" << fleet.describe();
  }
}

}  // namespace
}  // namespace csl::ccs
