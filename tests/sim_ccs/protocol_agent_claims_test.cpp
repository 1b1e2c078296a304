// The greedy consensus's claim lists (docs/CCS.md, "Greedy consensus"): a message's bids
// are for the stage after its claims, so they are taken only from a sender whose claims
// are the receiver's, claim for claim; of two lists of one length the lesser
// (claims_order) wins, as the longer does of two lengths, so agents that hold different
// lists (having heard different bids for a stage) end on one.
#include <gtest/gtest.h>

#include <compare>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "agent_exchange.h"
#include "instances.h"
#include "sim/ccs/protocol_agent.h"

namespace csl::ccs {
namespace {

using testing::exchange;

ProtocolOptions greedy() {
  ProtocolOptions o;
  o.allocator = AllocatorKind::Greedy;
  o.timeout_factor = 0;
  o.timeout_margin_seconds = 60;
  return o;
}

// Stage 0 decided two ways: t000 to a, or t000 to b. claims_order puts a's first (the
// same step and task, agent "a" before "b").
const std::vector<Claim> kToA = {Claim{"t000", "a", 50, 0}};
const std::vector<Claim> kToB = {Claim{"t000", "b", 158.1, 0}};

// a at the origin, b 3 km south, c 3 km north; four tasks east of a.
struct Fleet {
  PointMassCostModel model;
  TaskBook book;
  std::shared_ptr<const Epoch> epoch;
  std::vector<std::unique_ptr<ProtocolAgent>> agents;
  explicit Fleet(int size) {
    std::vector<std::string> ids;
    for (int i = 0; i < 4; ++i) {
      book[testing::numbered('t', i)] = testing::visit(1000.0 * (i + 1), 0);
      ids.push_back(testing::numbered('t', i));
    }
    const std::vector<Agent> all = {Agent{"a", {}, 20, 100},
                                    Agent{"b", sim::Pose{sim::Vec2(0, -3000), 0}, 20, 100},
                                    Agent{"c", sim::Pose{sim::Vec2(0, 3000), 0}, 20, 100}};
    std::vector<std::string> members;
    for (int i = 0; i < size; ++i) members.push_back(all[i].id);
    epoch = std::make_shared<const Epoch>(Epoch{0, members, ids});
    for (int i = 0; i < size; ++i) {
      agents.push_back(std::make_unique<ProtocolAgent>(all[i], book, model, greedy(), epoch, 0));
      agents.back()->set_tasks(ids, 0);
    }
  }
  ProtocolAgent& operator[](int i) { return *agents[i]; }
  // `to` receives a message of `from`'s carrying `claims` (and `bids`): as if `from` had
  // decided the stages so.
  void tell(int from, int to, const std::vector<Claim>& claims, const std::vector<Bid>& bids,
            double now) {
    AgentMessage m = agents[from]->message(now);
    m.claims = std::make_shared<const ClaimList>(ClaimList{claims, false, {}});
    m.bids = bids;
    agents[to]->receive(m, now);
  }
};

std::vector<std::string> bidders(const AgentMessage& m) {
  std::vector<std::string> out;
  for (const Bid& b : m.bids) out.push_back(b.agent);
  return out;
}

// Each task of the epoch is in the claims exactly once.
void expect_each_task_once(const ProtocolAgent& agent) {
  std::map<std::string, int> count;
  for (const Claim& c : agent.claims()) ++count[c.task];
  for (const std::string& t : agent.epoch().tasks) {
    EXPECT_EQ(count[t], 1) << agent.id() << ": " << t;
  }
  EXPECT_EQ(agent.claims().size(), agent.epoch().tasks.size()) << agent.id();
}

TEST(ProtocolAgentClaims, TakesNoBidsFromAMessageWhoseClaimsDifferFromItsOwnAtItsLength) {
  // a holds t000 to a and bids for stage 1; b's message, of t000 to b (after a's list),
  // bids for a stage 1 after other claims: a neither takes that bid nor, so, decides a
  // stage 1 from it (before the fix it did, the length being the same).
  Fleet f(2);
  f.tell(1, 0, kToA, {}, 0);
  f[0].update(1);
  ASSERT_EQ(f[0].claims(), kToA);
  ASSERT_EQ(bidders(f[0].message(1)), (std::vector<std::string>{"a"}));
  f.tell(1, 0, kToB, {Bid{"b", "t001", 170}}, 2);
  EXPECT_EQ(f[0].claims(), kToA);
  EXPECT_EQ(bidders(f[0].message(2)), (std::vector<std::string>{"a"}))
      << "a took a bid made after other claims";
  f[0].update(2);
  EXPECT_EQ(f[0].claims(), kToA) << "a decided a stage from a bid made after other claims";
}

TEST(ProtocolAgentClaims, AdoptsAClaimListOfItsLengthThatComesFirstAndDropsItsBidsForItsOwn) {
  // a holds t000 to b and bids after it; b's message holds t000 to a (the lesser list),
  // with b's bid after it: a adopts that list, drops its own bid (made after the other
  // claims) and takes b's, then decides stage 1 with its bid after the list it holds.
  Fleet f(2);
  f.tell(1, 0, kToB, {}, 0);
  f[0].update(1);
  ASSERT_EQ(f[0].claims(), kToB);
  f.tell(1, 0, kToA, {Bid{"b", "t001", 170}}, 2);
  EXPECT_EQ(f[0].claims(), kToA) << "a kept the list that comes after";
  EXPECT_EQ(bidders(f[0].message(2)), (std::vector<std::string>{"b"}));
  f[0].update(2);
  ASSERT_EQ(f[0].claims().size(), 2u);
  EXPECT_EQ(f[0].claims()[0], kToA[0]);
}

TEST(ProtocolAgentClaims, TwoAgentsHoldingDifferentClaimListsOfOneLengthAgreeOnOneAllocation) {
  // a holds t000 to a, b t000 to b (as if each had heard different bids for stage 0).
  // Before the fix each took the other's bids for its own next stage, both decided the
  // same claims after their different first ones, and the lists never met: t000 was a's
  // in a's plans and b's in b's.
  Fleet f(2);
  f.tell(1, 0, kToA, {}, 0);
  f.tell(0, 1, kToB, {}, 0);
  int round = 1;
  exchange(f[0], f[1], round, 12);
  ASSERT_TRUE(f[0].complete() && f[1].complete());
  EXPECT_EQ(f[0].claims(), f[1].claims());
  EXPECT_EQ(f[0].claims().front(), kToA.front()) << "the lesser list did not win";
  expect_each_task_once(f[0]);
  expect_each_task_once(f[1]);
  // And they hold one object (the Scale rule: comparing their lists is comparing pointers).
  EXPECT_EQ(f[0].message(round).claims, f[1].message(round).claims);
}

constexpr std::strong_ordering kLess = std::strong_ordering::less;
constexpr std::strong_ordering kEqual = std::strong_ordering::equal;
constexpr std::strong_ordering kGreater = std::strong_ordering::greater;

TEST(ClaimsOrder, PutsTheLongerListFirstThenTheLesserClaimByClaim) {
  const ClaimList to_a{kToA, false, {}}, to_b{kToB, false, {}}, none{{}, false, {}};
  EXPECT_EQ(claims_order(to_a, to_b), kLess);
  EXPECT_EQ(claims_order(to_b, to_a), kGreater);
  EXPECT_EQ(claims_order(to_a, ClaimList{kToA, false, {}}), kEqual);
  EXPECT_EQ(claims_order(to_b, none), kLess) << "the longer list first";
  // The step comes before the task: t001 as a's first step is before t000 as its second.
  EXPECT_EQ(claims_order(std::vector<Claim>{Claim{"t001", "a", 99, 0}},
                         std::vector<Claim>{Claim{"t000", "a", 1, 1}}), kLess);
  // The bid last, exactly.
  EXPECT_EQ(claims_order(std::vector<Claim>{Claim{"t000", "a", 50, 0}},
                         std::vector<Claim>{Claim{"t000", "a", 50.000001, 0}}), kLess);
}

TEST(ClaimsOrder, OrdersTwoListsThatExtendOneListByTheirLastClaimsAndOthersClaimByClaim) {
  const auto prefix = std::make_shared<const ClaimList>(ClaimList{kToA, false, {}});
  auto extended = [&](const Claim& last, const std::shared_ptr<const ClaimList>& from) {
    ClaimList l{from->claims, true, from};
    l.claims.push_back(last);
    return l;
  };
  // t001 as b's first step (step 0) comes before t001 as a's second.
  const Claim to_a{"t001", "a", 100, 1}, to_b{"t001", "b", 150, 0};
  EXPECT_EQ(claims_order(extended(to_a, prefix), extended(to_a, prefix)), kEqual);
  EXPECT_EQ(claims_order(extended(to_b, prefix), extended(to_a, prefix)), kLess);
  EXPECT_EQ(claims_order(extended(to_a, prefix), extended(to_b, prefix)), kGreater);
  // Lists that extend two objects (here of different claims) are compared claim by claim:
  // their first claims decide, not their last.
  const auto other = std::make_shared<const ClaimList>(ClaimList{kToB, false, {}});
  EXPECT_EQ(claims_order(extended(to_a, prefix), extended(to_b, other)), kLess);
  EXPECT_EQ(claims_order(extended(to_b, other), extended(to_a, prefix)), kGreater);
  // As is one that extends nothing (a list read from DDS).
  ClaimList read{kToB, false, {}};
  read.claims.push_back(to_a);
  EXPECT_EQ(claims_order(extended(to_a, prefix), read), kLess);
}

// Whether the delivery of `from`'s message to `to` in `round` is lost (30 %): splitmix64.
bool lost(unsigned seed, int round, int from, int to) {
  std::uint64_t z = (static_cast<std::uint64_t>(seed) << 32) ^
                    static_cast<std::uint64_t>(round * 9 + from * 3 + to);
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return z % 10 < 3;
}

TEST(ProtocolAgentClaims, ThreeAgentsHoldingThreeClaimListsOfOneLengthAgreeUnderLoss) {
  // a, b and c each hold a different first claim; 30 % of the deliveries are lost, over
  // 50 seeds: all three end on one allocation, of every task once (lists move only to
  // longer ones or, at one length, to lesser ones, so they do not go back and forth).
  for (unsigned seed = 1; seed <= 50; ++seed) {
    Fleet f(3);
    f.tell(1, 0, kToA, {}, 0);
    f.tell(0, 1, kToB, {}, 0);
    f.tell(0, 2, {Claim{"t001", "c", 158.1, 0}}, {}, 0);
    bool agreed = false;
    for (int round = 1; round < 80 && !agreed; ++round) {
      std::vector<AgentMessage> sent;
      for (int i = 0; i < 3; ++i) sent.push_back(f[i].message(round));
      for (int to = 0; to < 3; ++to) {
        for (int from = 0; from < 3; ++from) {
          if (from != to && !lost(seed, round, from, to)) f[to].receive(sent[from], round);
        }
      }
      for (int i = 0; i < 3; ++i) f[i].update(round);
      agreed = f[0].complete() && f[1].complete() && f[2].complete() &&
               f[0].claims() == f[1].claims() && f[1].claims() == f[2].claims();
    }
    ASSERT_TRUE(agreed) << "seed " << seed;
    expect_each_task_once(f[0]);
  }
}

}  // namespace
}  // namespace csl::ccs
