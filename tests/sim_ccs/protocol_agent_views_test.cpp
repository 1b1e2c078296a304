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

namespace csl::ccs {
namespace {

enum class Driver {
  EveryRound,  // set_tasks every round, before receiving (dds/vehicle_node.cpp)
  OnChange,    // set_tasks only when the agent's open tasks changed
};

struct Setup {
  AllocatorKind allocator;
  Driver driver;
};

constexpr double kRoundSeconds = 0.25;
constexpr double kTimeoutSeconds = 5;  // 20 rounds

// Agents that each have their own view of the open tasks (one book of definitions, so
// the guard on definitions never waits), in rounds: each live agent (set_tasks), receives
// what is due, updates, broadcasts. A delivery is lost when `lost` says so, and is delayed
// 1 + 0..jitter rounds.
class ViewFleet {
 public:
  ViewFleet(Setup setup, TaskBook book, unsigned seed) : setup_(setup), book_(std::move(book)), rng_(seed) {}

  // The agents in `initial` start together in epoch 5 (of a fleet that has been running)
  // of `open`.
  void start(const std::vector<Agent>& initial, const std::vector<std::string>& open) {
    Epoch epoch{5, {}, open};
    for (const Agent& a : initial) epoch.members.push_back(a.id);
    std::sort(epoch.members.begin(), epoch.members.end());
    const auto shared = std::make_shared<const Epoch>(std::move(epoch));
    for (const Agent& a : initial) add(a, shared, open);
  }
  // A new agent, alone in epoch -1, whose open tasks are `open`.
  void join(const Agent& agent, const std::vector<std::string>& open) {
    add(agent, std::make_shared<const Epoch>(Epoch{-1, {agent.id}, {}}), open);
  }
  void fail(const std::string& agent) { nodes_.erase(agent); }
  // The agent's open tasks from now on (a new Task_State read).
  void give(const std::string& agent, std::vector<std::string> open) {
    std::sort(open.begin(), open.end());
    nodes_.at(agent).view = std::move(open);
  }
  std::function<bool(const std::string& from, const std::string& to, int round)> lost =
      [](const std::string&, const std::string&, int) { return false; };
  int jitter = 0;

  void run_round() {
    const double now = kRoundSeconds * round_;
    for (auto& [id, n] : nodes_) {
      if (setup_.driver == Driver::EveryRound || n.given != n.view) {
        n.agent->set_tasks(n.view, now);
        n.given = n.view;
      }
      for (auto it = n.inbox.begin(); it != n.inbox.end();) {
        if (it->first > round_) break;
        n.agent->receive(*it->second, now);
        it = n.inbox.erase(it);
      }
      n.agent->update(now);
    }
    for (auto& [id, n] : nodes_) {
      const auto m = std::make_shared<const AgentMessage>(n.agent->message(now));
      for (auto& [to, peer] : nodes_) {
        if (to == id || lost(id, to, round_)) continue;
        const int delay = 1 + std::uniform_int_distribution<int>(0, jitter)(rng_);
        peer.inbox.emplace(round_ + delay, m);
      }
    }
    ++round_;
  }
  // Runs until every live agent has allocated `open` alike, at most `rounds` rounds; the
  // rounds it took, or -1.
  int run_until_allocated(const std::vector<std::string>& open, int rounds) {
    for (int k = 0; k < rounds; ++k) {
      if (allocated(open)) return k;
      run_round();
    }
    return allocated(open) ? rounds : -1;
  }
  // Every live agent is in one epoch of exactly the live agents and `open`, complete, with
  // the same claims, each task of `open` once.
  [[nodiscard]] bool allocated(const std::vector<std::string>& open) const {
    std::vector<std::string> live;
    for (const auto& [id, n] : nodes_) live.push_back(id);
    const ProtocolAgent& first = *nodes_.begin()->second.agent;
    std::multiset<std::string> claimed;
    for (const Claim& c : first.claims()) claimed.insert(c.task);
    if (claimed != std::multiset<std::string>(open.begin(), open.end())) return false;
    for (const auto& [id, n] : nodes_) {
      const ProtocolAgent& a = *n.agent;
      if (!a.complete() || a.epoch().members != live || a.epoch().tasks != open ||
          !(a.epoch() == first.epoch()) || a.claims().size() != first.claims().size()) {
        return false;
      }
      for (std::size_t i = 0; i < a.claims().size(); ++i) {
        if (a.claims()[i].task != first.claims()[i].task ||
            a.claims()[i].agent != first.claims()[i].agent) {
          return false;
        }
      }
    }
    return true;
  }
  [[nodiscard]] int round() const { return round_; }
  [[nodiscard]] std::string describe() const {
    std::string out;
    for (const auto& [id, n] : nodes_) {
      const Epoch& e = n.agent->epoch();
      out += id + ": epoch " + std::to_string(e.number) + " members";
      for (const auto& m : e.members) out += " " + m;
      out += " tasks";
      for (const auto& t : e.tasks) out += " " + t;
      out += " view";
      for (const auto& t : n.view) out += " " + t;
      out += n.agent->complete() ? " complete\n" : " incomplete\n";
    }
    return out;
  }

 private:
  struct Node {
    std::unique_ptr<ProtocolAgent> agent;
    std::vector<std::string> view;
    std::optional<std::vector<std::string>> given;  // the last set_tasks's
    std::multimap<int, std::shared_ptr<const AgentMessage>> inbox;  // by due round
  };
  void add(const Agent& agent, SharedEpoch epoch, std::vector<std::string> open) {
    ProtocolOptions o;
    o.allocator = setup_.allocator;
    o.timeout_factor = 0;
    o.timeout_margin_seconds = kTimeoutSeconds;
    Node n;
    n.agent = std::make_unique<ProtocolAgent>(agent, book_, model_, o, std::move(epoch),
                                              kRoundSeconds * round_);
    nodes_.emplace(agent.id, std::move(n));
    give(agent.id, std::move(open));
  }

  Setup setup_;
  TaskBook book_;
  PointMassCostModel model_;
  std::mt19937 rng_;
  std::map<std::string, Node> nodes_;
  int round_ = 0;
};

Agent agent(const std::string& id, double x) { return Agent{id, sim::Pose{sim::Vec2(x, 0), 0}, 20, 100}; }

TaskBook tasks(int count) {
  TaskBook book;
  for (int i = 0; i < count; ++i) book[testing::numbered('t', i)] = testing::visit(1000.0 * i, 2000);
  return book;
}

std::vector<std::string> first_ids(int count) {
  std::vector<std::string> out;
  for (int i = 0; i < count; ++i) out.push_back(testing::numbered('t', i));
  return out;
}

class ProtocolAgentViews : public ::testing::TestWithParam<Setup> {};

TEST_P(ProtocolAgentViews, TheNewOpenTasksAreAllocatedThoughAnAgentThatHadNotReadThemStartedAnEpochAndFailed) {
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

TEST_P(ProtocolAgentViews, StaggeredTaskStatesWithLossAJoinerAndAFailureAreAllocatedWithinBoundedRounds) {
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
  const std::vector<std::string> new_open = {"t000", "t001", "t002", "t003", "t005", "t006", "t007"};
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
      events[start + pick(kWindow)].push_back([&fleet, id, &new_open] { fleet.give(id, new_open); });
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
    ::testing::Values(Setup{AllocatorKind::Greedy, Driver::EveryRound},
                      Setup{AllocatorKind::Greedy, Driver::OnChange},
                      Setup{AllocatorKind::Improved, Driver::EveryRound},
                      Setup{AllocatorKind::Improved, Driver::OnChange}),
    [](const ::testing::TestParamInfo<Setup>& param) {
      return std::string(param.param.allocator == AllocatorKind::Greedy ? "Greedy" : "PlanConsensus") +
             (param.param.driver == Driver::EveryRound ? "SetTasksEveryRound" : "SetTasksOnChange");
    });

}  // namespace
}  // namespace csl::ccs
