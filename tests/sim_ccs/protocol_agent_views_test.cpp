// The own-view guard of ProtocolAgent (docs/CCS.md, "Greedy consensus" and "Plan
// consensus"): an agent bids (greedy) or proposes (plan consensus) only in an epoch whose
// tasks are the open tasks it was last given (set_tasks). These tests check that the
// guard cannot stall the fleet: when the agents are given one new Task_State at
// different rounds, with loss, a member joining and a member failing, the fleet still
// allocates the new open tasks within a bounded number of rounds, whether its driver
// calls set_tasks every round (as the DDS vehicle node and the simulator do) or only
// when the agent's open tasks change (as the header's contract allows).
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "instances.h"
#include "sim/ccs/protocol_agent.h"
#include "view_fleet.h"

namespace csl::ccs {
namespace {

using testing::Driver;
using testing::FleetSetup;
using testing::ViewFleet;

Agent agent(const std::string& id, double x) {
  return Agent{id, sim::Pose{sim::Vec2(x, 0), 0}, 20, 100};
}

TaskBook tasks(int count) {
  TaskBook book;
  for (int i = 0; i < count; ++i) {
    book[testing::numbered('t', i)] = testing::visit(1000.0 * i, 2000);
  }
  return book;
}

std::vector<std::string> first_ids(int count) {
  std::vector<std::string> out;
  for (int i = 0; i < count; ++i) out.push_back(testing::numbered('t', i));
  return out;
}

class ProtocolAgentViews : public ::testing::TestWithParam<FleetSetup> {};

TEST_P(ProtocolAgentViews,
       TheNewOpenTasksAreAllocatedThoughAnAgentThatHadNotReadThemStartedAnEpochAndFailed) {
  // a, b and c have allocated t000-t003; t003 is done: the new open tasks are t000-t002.
  // a and c read that at round R; b has not. d joins with the new Task_State read, and its
  // first message reaches only b, which starts the epoch with d, of its own open tasks
  // (t000-t003: the greater epoch, its members being more; d, alone in epoch 0 of its
  // own, adopts the fleet's and starts the same). Everyone adopts it, then b
  // fails before reading the new Task_State. No agent whose open tasks are t000-t002
  // bids or proposes in that epoch, and when they leave b out, the membership's new
  // epoch keeps its tasks: with a driver that calls set_tasks only when the open tasks
  // change, nothing would start an epoch of t000-t002 again.
  const TaskBook book = tasks(4);
  const std::vector<std::string> all = first_ids(4), rest = first_ids(3);
  ViewFleet fleet(GetParam(), book, 1);
  fleet.start({agent("a", 0), agent("b", 3000), agent("c", 6000)}, all);
  ASSERT_GE(fleet.run_until_allocated(all, 40), 0) << fleet.describe();
  const int join = fleet.round();
  fleet.join(agent("d", 9000), rest);
  fleet.lost = [&](const std::string& from, const std::string& to, int round) {
    return from == "d" && to != "b" && round == join;
  };
  fleet.run_round();  // d's first message, to b only
  fleet.give("a", rest);
  fleet.give("c", rest);
  fleet.run_round();  // b starts the epoch with d, of t000-t003
  fleet.run_round();  // everyone adopts it
  fleet.fail("b");
  const int rounds = fleet.run_until_allocated(rest, 120);
  EXPECT_GE(rounds, 0) << "stalled:\n" << fleet.describe();
}

TEST_P(ProtocolAgentViews,
       StaggeredTaskStatesWithLossAJoinerAndAFailureAreAllocatedWithinBoundedRounds) {
  // Four agents have allocated t000-t005. A new Task_State (t004 done, t006 and t007
  // added) reaches each at its own round within 2 rounds; within the same rounds a fifth
  // agent joins (with the old or the new Task_State; it reads the new one up to 6 rounds
  // later) and one of the four fails before it reads it; 30 % loss, jitter of 2 rounds.
  // Over 400 seeds (plan consensus: 200) the live agents allocate the new open tasks
  // within 160 rounds of the last event (a failed member is left out after 20 rounds of
  // silence). Before the fix (ProtocolAgent::update leaves an epoch not of its own open
  // tasks), with set_tasks only on change, 9 of the 400 and 4 of the 200 stalled.
  const TaskBook book = tasks(8);
  const std::vector<std::string> old_open = first_ids(6);
  const std::vector<std::string> new_open = {"t000", "t001", "t002", "t003",
                                             "t005", "t006", "t007"};
  // Plan consensus proposes at every epoch (~3.5 ms a seed): fewer seeds.
  const unsigned seeds = GetParam().allocator == AllocatorKind::Greedy ? 400 : 200;
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    std::mt19937 rng(seed);
    const auto pick = [&](int most) { return std::uniform_int_distribution<int>(0, most)(rng); };
    ViewFleet fleet(GetParam(), book, seed);
    std::vector<Agent> four;
    for (int i = 0; i < 4; ++i) four.push_back(agent(testing::numbered('a', i), 3000.0 * i));
    fleet.start(four, old_open);
    ASSERT_GE(fleet.run_until_allocated(old_open, 40), 0) << "seed " << seed;
    fleet.jitter = 2;
    auto loss = std::make_shared<std::mt19937>(seed * 7919u);
    fleet.lost = [loss](const std::string&, const std::string&, int) {
      return std::uniform_real_distribution<double>(0, 1)(*loss) < 0.3;
    };
    const int start = fleet.round();
    constexpr int kWindow = 2;
    std::map<int, std::vector<std::function<void()>>> events;
    std::vector<std::string> ids;
    for (const Agent& a : four) ids.push_back(a.id);
    const std::string failing = ids[pick(3)];
    for (const std::string& id : ids) {
      if (id == failing) continue;
      events[start + pick(kWindow)].push_back(
          [&fleet, id, &new_open] { fleet.give(id, new_open); });
    }
    const bool joiner_reads_late = pick(1) == 1;
    const int join = start + pick(kWindow), read = join + pick(6);
    events[join].push_back([&] {
      fleet.join(agent("a004", 12000), joiner_reads_late ? old_open : new_open);
    });
    events[read].push_back([&] { fleet.give("a004", new_open); });
    events[start + pick(kWindow)].push_back([&] { fleet.fail(failing); });
    const int last = events.rbegin()->first;
    while (fleet.round() <= last) {
      if (const auto it = events.find(fleet.round()); it != events.end()) {
        for (const auto& e : it->second) e();
      }
      fleet.run_round();
    }
    EXPECT_GE(fleet.run_until_allocated(new_open, 160), 0)
        << "seed " << seed << ", stalled:\n" << fleet.describe();
  }
}

INSTANTIATE_TEST_SUITE_P(
    ProtocolsAndDrivers, ProtocolAgentViews,
    ::testing::Values(FleetSetup{AllocatorKind::Greedy, Driver::EveryRound},
                      FleetSetup{AllocatorKind::Greedy, Driver::OnChange},
                      FleetSetup{AllocatorKind::Improved, Driver::EveryRound},
                      FleetSetup{AllocatorKind::Improved, Driver::OnChange}),
    [](const ::testing::TestParamInfo<FleetSetup>& param) { return testing::name(param.param); });

}  // namespace
}  // namespace csl::ccs
