// Where an agent's plans start in an epoch (ProtocolAgent::set_started, clear_started,
// give_up_started), with either protocol.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "agent_exchange.h"
#include "instances.h"
#include "sim/ccs/protocol_agent.h"

namespace csl::ccs {
namespace {

using testing::exchange;

ProtocolOptions with(AllocatorKind allocator) {
  ProtocolOptions o;
  o.allocator = allocator;
  return o;
}

std::vector<Claim> claims_of(const ProtocolAgent& agent, const std::string& who) {
  std::vector<Claim> out;
  for (const Claim& c : agent.claims()) {
    if (c.agent == who) out.push_back(c);
  }
  return out;
}

// a at the origin, b 3 km south; two tasks 1 and 2 km east of a. a has started a step
// that ends 10 km north in 100 s: planned from there, both tasks go to b.
struct TwoAgents {
  PointMassCostModel model;
  TaskBook book;
  std::shared_ptr<const Epoch> epoch = std::make_shared<const Epoch>(Epoch{0, {"a", "b"}, {}});
  std::unique_ptr<ProtocolAgent> a, b;
  explicit TwoAgents(AllocatorKind allocator) {
    book["t000"] = testing::visit(1000, 0);
    book["t001"] = testing::visit(2000, 0);
    a = std::make_unique<ProtocolAgent>(Agent{"a", {}, 20, 100}, book, model, with(allocator),
                                        epoch, 0);
    b = std::make_unique<ProtocolAgent>(Agent{"b", sim::Pose{sim::Vec2(0, -3000), 0}, 20, 100},
                                        book, model, with(allocator), epoch, 0);
    a->set_started(sim::Pose{sim::Vec2(0, 10000), 0}, 100, false);
    a->set_tasks({"t000", "t001"}, 0);
    b->set_tasks({"t000", "t001"}, 0);
  }
};

class ProtocolAgentStart : public ::testing::TestWithParam<AllocatorKind> {};

TEST_P(ProtocolAgentStart, AStepGivenUpNoLongerDelaysTheAgentsPlan) {
  TwoAgents f(GetParam());
  int round = 1;
  exchange(*f.a, *f.b, round, 10);
  ASSERT_TRUE(f.a->complete() && f.b->complete());
  EXPECT_TRUE(claims_of(*f.a, "a").empty()) << "a, busy 10 km away, should take nothing";
  const int number = f.a->epoch().number;
  f.a->give_up_started(round);  // another vehicle keeps that step
  EXPECT_EQ(f.a->epoch().number, number + 1);
  exchange(*f.a, *f.b, round, 10);
  ASSERT_TRUE(f.a->complete() && f.b->complete());
  EXPECT_TRUE(f.b->epoch() == f.a->epoch());
  const std::vector<Claim> mine = claims_of(*f.a, "a");
  ASSERT_FALSE(mine.empty()) << "a, free at the origin, is 1 km from t000";
  EXPECT_LT(mine.front().bid, 100) << "a is planned from its pose, now";
  EXPECT_EQ(f.a->message(round).current_task_seconds, mine.front().bid);
  EXPECT_EQ(claims_of(*f.b, "a").size(), mine.size());
}

TEST_P(ProtocolAgentStart, AStepThatEndedKeepsTheEpochsPlan) {
  // Re-planning hysteresis (docs/CCS.md): the start state of a step flown to its end was
  // right, so clearing it begins no epoch.
  TwoAgents f(GetParam());
  int round = 1;
  exchange(*f.a, *f.b, round, 10);
  ASSERT_TRUE(f.a->complete());
  const int number = f.a->epoch().number;
  f.a->clear_started();
  exchange(*f.a, *f.b, round, 5);
  EXPECT_EQ(f.a->epoch().number, number);
  EXPECT_TRUE(claims_of(*f.a, "a").empty());
}

TEST_P(ProtocolAgentStart, GivingUpWithoutAStartedStepKeepsTheEpoch) {
  TwoAgents f(GetParam());
  f.a->clear_started();
  f.a->set_tasks({"t000"}, 1);  // a new epoch, begun without a started step
  const int number = f.a->epoch().number;
  f.a->give_up_started(1);
  EXPECT_EQ(f.a->epoch().number, number);
}

INSTANTIATE_TEST_SUITE_P(BothProtocols, ProtocolAgentStart,
                         ::testing::Values(AllocatorKind::Improved, AllocatorKind::Greedy),
                         [](const ::testing::TestParamInfo<AllocatorKind>& param) {
                           return std::string(param.param == AllocatorKind::Greedy ? "Greedy"
                                                                                  : "PlanConsensus");
                         });

}  // namespace
}  // namespace csl::ccs
