// One-way links (docs/CCS.md, "Network and membership"): a member that no longer hears
// another directly keeps it in the epoch while a member it hears relays it, for both
// protocols, over the fleet the vehicle processes make (consensus_async_fleet.h: own
// books, loss, reordering, no lock-step). The lease there is 60 s (240 rounds).
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "consensus_async_fleet.h"
#include "instances.h"
#include "sim/ccs/protocol_agent.h"

namespace csl::ccs {
namespace {

using testing::AsyncFleet;

TaskBook six_tasks() {
  TaskBook book;
  for (int i = 0; i < 6; ++i) book[testing::numbered('t', i)] = testing::visit(1000.0 * i, 2000);
  return book;
}

// The protocol a test runs, named in ctest's listing.
struct Protocol {
  AllocatorKind kind;
};
std::string name(const Protocol& p) {
  return p.kind == AllocatorKind::Improved ? "PlanConsensus" : "GreedyConsensus";
}
void PrintTo(const Protocol& p, std::ostream* out) { *out << name(p); }

AsyncFleet::Options lossy(const Protocol& p) {
  AsyncFleet::Options o;  // 30 % loss, jitter, skipped rounds, duplicates, stale samples
  o.allocator = p.kind;
  return o;
}

class ProtocolAgentLinks : public ::testing::TestWithParam<Protocol> {};

// Runs `fleet` until it agrees on `tasks`, for at most `rounds` rounds.
::testing::AssertionResult agrees_within(AsyncFleet& fleet, const TaskBook& tasks, int rounds) {
  for (int k = 0; k < rounds && !fleet.agreed_on(tasks); ++k) fleet.run(1);
  if (fleet.agreed_on(tasks)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "not agreed after " << rounds << " rounds\n"
                                       << fleet.describe();
}

// The fleet hears itself for 40 rounds, then a0's messages stop reaching a1 and `tasks`
// are published: it agrees on them within half the lease and as long again.
::testing::AssertionResult agrees_over_a_one_way_link(AsyncFleet& fleet, const TaskBook& tasks) {
  fleet.run(40);
  fleet.cut(0, 1);
  fleet.publish(tasks);
  return agrees_within(fleet, tasks, 480);
}

// a0's messages stop reaching a1; a1 still reaches a0, and a2 hears both. Without relays
// a1 timed a0 out and started epochs without it while a0 started epochs naming itself,
// which a2 adopted: they never shared an epoch again and nothing was decided.
TEST_P(ProtocolAgentLinks, AgreesOnEveryTaskOnceWhenOneLinkBecomesOneWayAndKeepsTheEpoch) {
  const TaskBook tasks = six_tasks();
  for (unsigned seed = 1; seed <= 5; ++seed) {
    AsyncFleet fleet(lossy(GetParam()), seed);
    ASSERT_TRUE(agrees_over_a_one_way_link(fleet, tasks)) << "seed " << seed;
    const int epoch = fleet.node(1).epoch().number;
    fleet.run(960);  // four leases: a1 never times a0 out
    EXPECT_TRUE(fleet.agreed_on(tasks)) << "seed " << seed << "\n" << fleet.describe();
    EXPECT_EQ(fleet.node(1).epoch().number, epoch) << "seed " << seed;
    EXPECT_GT(fleet.relays(), 0u);
  }
}

// Both ways cut: a0 and a1 reach each other only through a2 (a line, as radios of short
// range in a row), and still plan as one fleet.
TEST_P(ProtocolAgentLinks, TwoMembersThatHearOnlyAThirdPlanAsOneFleetThroughIt) {
  const TaskBook tasks = six_tasks();
  for (unsigned seed = 1; seed <= 5; ++seed) {
    AsyncFleet fleet(lossy(GetParam()), seed);
    fleet.run(40);
    fleet.cut(0, 1);
    fleet.cut(1, 0);
    fleet.publish(tasks);
    ASSERT_TRUE(agrees_within(fleet, tasks, 480)) << "seed " << seed;
    const int epoch = fleet.node(0).epoch().number;
    fleet.run(960);
    EXPECT_TRUE(fleet.agreed_on(tasks)) << "seed " << seed << "\n" << fleet.describe();
    EXPECT_EQ(fleet.node(0).epoch().number, epoch) << "seed " << seed;
  }
}

// The link is one-way before a0 is heard at all: a1 learns of a0 only from the epoch a2
// starts with it, and keeps it only through a2's relays.
TEST_P(ProtocolAgentLinks, AMemberNeverHeardDirectlyJoinsThroughAThirdAndIsPlannedFor) {
  const TaskBook tasks = six_tasks();
  for (unsigned seed = 1; seed <= 5; ++seed) {
    AsyncFleet fleet(lossy(GetParam()), seed);
    fleet.cut(0, 1);
    fleet.publish(tasks);
    ASSERT_TRUE(agrees_within(fleet, tasks, 960)) << "seed " << seed;
    const int epoch = fleet.node(1).epoch().number;
    fleet.run(960);
    EXPECT_EQ(fleet.node(1).epoch().number, epoch) << "seed " << seed << "\n" << fleet.describe();
  }
}

// Relays are of members heard directly, so they stop when the member falls silent: a0,
// heard by a1 only through a2, goes silent to everyone and is timed out by both.
TEST_P(ProtocolAgentLinks, AMemberHeardOnlyThroughARelayTimesOutWhenItFallsSilent) {
  const TaskBook tasks = six_tasks();
  for (unsigned seed = 1; seed <= 5; ++seed) {
    AsyncFleet fleet(lossy(GetParam()), seed);
    ASSERT_TRUE(agrees_over_a_one_way_link(fleet, tasks)) << "seed " << seed;
    fleet.cut(0, 2);  // a0 is heard by nobody now
    const std::vector<std::string> rest = {testing::numbered('a', 1), testing::numbered('a', 2)};
    int rounds = 0;
    for (; rounds < 480; ++rounds) {
      fleet.run(1);
      if (fleet.node(1).epoch().members == rest && fleet.node(2).epoch().members == rest) break;
    }
    // The lease from a0's last message, a relay's latency and skipped rounds later (the
    // relays carry how long ago the relayer heard a0, so they add no time of their own;
    // measured 241-248 rounds).
    EXPECT_LE(rounds, 240 + 20) << "seed " << seed << "\n" << fleet.describe();
    EXPECT_GE(rounds, 200) << "seed " << seed;  // not before the lease
  }
}

// Epochs that follow each other for longer than the lease (here the Task_State reaches
// the agents up to 20 rounds apart, each a new epoch, against a lease of 20 rounds) do
// not stop the relays: the lacks a relayer was told go on with its next epoch. (Before
// 2026-12-18 they did, a1 timed a0 out, and 38 of these 40 runs never agreed; over DDS,
// one run in five of DdsProcesses.AOneWayLink... did not finish in 90 s.)
TEST_P(ProtocolAgentLinks, AgreesOnEachBatchThoughEpochsFollowEachOtherForLongerThanTheLease) {
  const TaskBook first = six_tasks();
  TaskBook second = first;
  for (int i = 6; i < 9; ++i) second[testing::numbered('t', i)] = testing::visit(1000.0 * i, 3000);
  for (unsigned seed = 1; seed <= 20; ++seed) {
    AsyncFleet::Options o = lossy(GetParam());
    o.lease_seconds = 5;
    AsyncFleet fleet(o, seed);
    ASSERT_TRUE(agrees_over_a_one_way_link(fleet, first)) << "seed " << seed;
    fleet.publish(second);
    ASSERT_TRUE(agrees_within(fleet, second, 480)) << "seed " << seed;
  }
}

// a1 cannot hear a0, and the relayer a2 falls silent to a1 for longer than the lease, so
// a1 times a0 (and a2) out. Once a2 is heard again, a1's epochs leave a0 out, which a2
// hears: a2 relays a0 in the epochs that name it again, and the three plan as one. (Before
// 2026-12-18 a1 dropped a0 at once from every epoch that named it, before telling anyone
// that it lacked it, and a2 added it back: their epochs followed each other for good.)
TEST_P(ProtocolAgentLinks, AMemberTimedOutForWantOfRelaysIsTakenBackOnceTheRelayerIsHeard) {
  const TaskBook tasks = six_tasks();
  TaskBook more = tasks;
  more[testing::numbered('t', 6)] = testing::visit(6000, 3000);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    AsyncFleet fleet(lossy(GetParam()), seed);
    ASSERT_TRUE(agrees_over_a_one_way_link(fleet, tasks)) << "seed " << seed;
    fleet.cut(2, 1);
    fleet.run(400);  // more than the lease (240 rounds): a1 is alone
    ASSERT_EQ(fleet.node(1).epoch().members.size(), 1u) << "seed " << seed << "\n" << fleet.describe();
    fleet.mend(2, 1);
    fleet.publish(more);
    ASSERT_TRUE(agrees_within(fleet, more, 480)) << "seed " << seed;
  }
}

// Thirty agents joining one by one make epochs that lose a member now and then (one made
// by an agent that had not heard of the latest joiner yet), which the others relay for a
// window or two (7,000-35,000 relays here): then nothing more is relayed. (Less loss,
// jitter and skipping than lossy(): with those, at thirty agents, the one sample kept per
// sender is now and then overwritten before it is read for half a lease, a lack that is
// relayed, as it should be.)
TEST_P(ProtocolAgentLinks, RelaysOfMembersLeftOutWhileAgentsJoinStopWithinTwoWindows) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    AsyncFleet::Options o = lossy(GetParam());
    o.agents = 30;
    o.loss = 0.1;
    o.skip = 0.1;
    o.jitter = 1;
    AsyncFleet fleet(o, seed);
    fleet.run(200);  // all have joined
    ASSERT_EQ(fleet.node(0).epoch().members.size(), 30u) << "seed " << seed;
    fleet.run(240);  // two windows of half the lease
    const std::size_t before = fleet.relays();
    fleet.run(400);
    EXPECT_EQ(fleet.relays(), before) << "seed " << seed;
  }
}

// On a fleet where every member hears every other, nothing is relayed: the 1,000-vehicle
// benchmarks pay only each message's bits.
TEST_P(ProtocolAgentLinks, NothingIsRelayedWhileEveryMemberHearsEveryOther) {
  const TaskBook tasks = six_tasks();
  AsyncFleet::Options o = lossy(GetParam());
  o.loss = 0.1;
  AsyncFleet fleet(o, 1);
  fleet.run(40);
  fleet.publish(tasks);
  ASSERT_TRUE(agrees_within(fleet, tasks, 480));
  fleet.run(480);
  EXPECT_EQ(fleet.relays(), 0u);
}

INSTANTIATE_TEST_SUITE_P(BothProtocols, ProtocolAgentLinks,
                         ::testing::Values(Protocol{AllocatorKind::Improved},
                                           Protocol{AllocatorKind::Greedy}),
                         [](const ::testing::TestParamInfo<Protocol>& param) {
                           return name(param.param);
                         });

}  // namespace
}  // namespace csl::ccs
