// Plan consensus as the vehicle processes run it over DDS (docs/DDS.md): every agent has
// its own book of task definitions (its own copy of the Task_State, which reaches the
// vehicles at different times), the agents' rounds are not in lock-step, and a message
// may be lost, delayed, reordered or delivered twice. The in-process tests
// (distributed_test.cpp) share one book and run in lock-step.
#include <gtest/gtest.h>

#include <set>

#include "instances.h"
#include "sim/ccs/protocol_agent.h"

namespace csl::ccs {
namespace {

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

// Rounds of two agents that hear each other every round.
void exchange(ProtocolAgent& a, ProtocolAgent& b, int& round, int rounds) {
  for (int k = 0; k < rounds; ++k, ++round) {
    const AgentMessage ma = a.message(round), mb = b.message(round);
    a.receive(mb, round);
    b.receive(ma, round);
    a.update(round);
    b.update(round);
  }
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

}  // namespace
}  // namespace csl::ccs
