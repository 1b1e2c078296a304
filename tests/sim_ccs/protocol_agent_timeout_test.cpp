// When a silent member times out (ProtocolAgent, "Membership" in docs/CCS.md), with
// either protocol: its silence counts from when it was last heard, whatever epochs began
// since; only a member never heard gets a grace from the epoch's start.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "agent_exchange.h"
#include "instances.h"
#include "sim/ccs/protocol_agent.h"

namespace csl::ccs {
namespace {

using testing::exchange;

constexpr double kTimeout = 10;  // seconds (rounds are one second apart)

ProtocolOptions with(AllocatorKind allocator) {
  ProtocolOptions o;
  o.allocator = allocator;
  o.timeout_factor = 0;
  o.timeout_margin_seconds = kTimeout;
  return o;
}

// a at the origin and b 3 km south; three tasks east of a.
struct TwoAgents {
  PointMassCostModel model;
  TaskBook book;
  std::shared_ptr<const Epoch> epoch = std::make_shared<const Epoch>(Epoch{0, {"a", "b"}, {}});
  std::unique_ptr<ProtocolAgent> a, b;
  explicit TwoAgents(AllocatorKind allocator) {
    book["t000"] = testing::visit(1000, 0);
    book["t001"] = testing::visit(2000, 0);
    book["t002"] = testing::visit(3000, 0);
    a = std::make_unique<ProtocolAgent>(Agent{"a", {}, 20, 100}, book, model, with(allocator),
                                        epoch, 0);
    b = std::make_unique<ProtocolAgent>(Agent{"b", sim::Pose{sim::Vec2(0, -3000), 0}, 20, 100},
                                        book, model, with(allocator), epoch, 0);
    a->set_tasks({"t000", "t001", "t002"}, 0);
    b->set_tasks({"t000", "t001", "t002"}, 0);
  }
};

// The round at which `agent`, updated alone every second from `round` on, leaves `gone`
// out of its epoch; `on_round` runs before each update. -1 if not within `rounds`.
template <typename OnRound>
int round_dropping(ProtocolAgent& agent, const std::string& gone, int round, int rounds,
                   OnRound on_round) {
  for (int end = round + rounds; round < end; ++round) {
    on_round(round);
    agent.update(round);
    const std::vector<std::string>& members = agent.epoch().members;
    if (std::find(members.begin(), members.end(), gone) == members.end()) return round;
  }
  return -1;
}

class ProtocolAgentTimeout : public ::testing::TestWithParam<AllocatorKind> {};

TEST_P(ProtocolAgentTimeout, AMemberSilentBeforeANewEpochTimesOutFromWhenItWasLastHeard) {
  // b falls silent after round `last`; 4 s later a's open tasks change (a new epoch, as
  // when the engine's Task_State changes or a peer's task reopens). b still times out
  // kTimeout after it was last heard, not kTimeout after the new epoch began.
  TwoAgents f(GetParam());
  int round = 1;
  exchange(*f.a, *f.b, round, 5);
  ASSERT_TRUE(f.a->complete());
  const int last = round - 1;  // b's last message reached a in this round
  const int number = f.a->epoch().number;
  const int dropped = round_dropping(*f.a, "b", round, 30, [&](int now) {
    if (now == last + 4) f.a->set_tasks({"t000", "t001"}, now);
  });
  EXPECT_GT(f.a->epoch().number, number + 1) << "the new tasks' epoch did not begin";
  EXPECT_EQ(dropped, last + static_cast<int>(kTimeout) + 1)
      << "the epoch that began at " << last + 4 << " granted the silent member a fresh timeout";
  EXPECT_EQ(f.a->epoch().members, (std::vector<std::string>{"a"}));
  EXPECT_EQ(f.a->epoch().tasks, (std::vector<std::string>{"t000", "t001"}));
}

TEST_P(ProtocolAgentTimeout, EpochsThatFollowEachOtherDoNotKeepASilentMemberIn) {
  // A new epoch every 3 s (less than the timeout): b, silent, is still left out once
  // kTimeout has passed since it was heard.
  TwoAgents f(GetParam());
  int round = 1;
  exchange(*f.a, *f.b, round, 5);
  const int last = round - 1;
  const std::vector<std::vector<std::string>> views = {{"t000", "t001", "t002"},
                                                       {"t000", "t001"}};
  int changes = 0;
  const int dropped = round_dropping(*f.a, "b", round, 40, [&](int now) {
    if ((now - last) % 3 == 0) f.a->set_tasks(views[++changes % 2], now);
  });
  EXPECT_EQ(dropped, last + static_cast<int>(kTimeout) + 1);
  EXPECT_GE(changes, 3);
}

TEST_P(ProtocolAgentTimeout, AMemberNeverHeardIsGivenATimeoutFromTheEpochsStart) {
  // a adopts, at 20 s, an epoch from b that names c, which a has never heard: c has a
  // grace of kTimeout from then (it may not have reached a yet), and is left out after.
  TwoAgents f(GetParam());
  int round = 20;
  auto three = std::make_shared<const Epoch>(Epoch{5, {"a", "b", "c"}, {"t000", "t001", "t002"}});
  AgentMessage m = f.b->message(round);
  m.epoch = three;
  m.member_index = 1;
  f.a->receive(m, round);
  f.a->update(round);
  ASSERT_EQ(f.a->epoch().members, (std::vector<std::string>{"a", "b", "c"}));
  int dropped = -1;
  for (++round; round < 40 && dropped < 0; ++round) {
    AgentMessage heartbeat = f.b->message(round);
    heartbeat.epoch = f.a->shared_epoch();
    heartbeat.member_index = 1;
    f.a->receive(heartbeat, round);  // b is heard every round
    f.a->update(round);
    const std::vector<std::string>& members = f.a->epoch().members;
    if (std::find(members.begin(), members.end(), "c") == members.end()) dropped = round;
  }
  EXPECT_EQ(dropped, 20 + static_cast<int>(kTimeout) + 1);
  EXPECT_EQ(f.a->epoch().members, (std::vector<std::string>{"a", "b"}));
}

INSTANTIATE_TEST_SUITE_P(BothProtocols, ProtocolAgentTimeout,
                         ::testing::Values(AllocatorKind::Improved, AllocatorKind::Greedy),
                         [](const ::testing::TestParamInfo<AllocatorKind>& param) {
                           return std::string(param.param == AllocatorKind::Greedy ? "Greedy"
                                                                                  : "PlanConsensus");
                         });

}  // namespace
}  // namespace csl::ccs
