#pragma once
// Protocol agents that each have their own view of the open tasks, in rounds, for the
// tests of the own-view guard and of restarts (protocol_agent_views_test.cpp,
// protocol_agent_restart_test.cpp): the driver calls set_tasks every round or only when
// the agent's open tasks change; a delivery can be lost on demand (`lost`) and delayed.
#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "sim/ccs/protocol_agent.h"

namespace csl::ccs::testing {

enum class Driver {
  EveryRound,  // set_tasks every round, before receiving (dds/vehicle_node.cpp)
  OnChange,    // set_tasks only when the agent's open tasks changed
};

struct FleetSetup {
  AllocatorKind allocator;
  Driver driver;
};

// The parameters' names, in the test names and in gtest's messages.
inline std::string name(Driver driver) {
  return driver == Driver::EveryRound ? "SetTasksEveryRound" : "SetTasksOnChange";
}
inline std::string name(const FleetSetup& setup) {
  return (setup.allocator == AllocatorKind::Greedy ? "Greedy" : "PlanConsensus") +
         name(setup.driver);
}
inline void PrintTo(Driver driver, std::ostream* out) { *out << name(driver); }
inline void PrintTo(const FleetSetup& setup, std::ostream* out) { *out << name(setup); }

constexpr double kRoundSeconds = 0.25;
constexpr double kTimeoutSeconds = 5;  // 20 rounds

// Agents that each have their own view of the open tasks (one book of definitions, so
// the guard on definitions never waits), in rounds: each live agent (set_tasks), receives
// what is due, updates, broadcasts. A delivery is lost when `lost` says so, and is delayed
// 1 + 0..jitter rounds.
class ViewFleet {
 public:
  ViewFleet(FleetSetup setup, TaskBook book, unsigned seed)
      : setup_(setup), book_(std::move(book)), rng_(seed) {}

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
  // The agent stops (its process died): it no longer sends nor receives.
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
  // The first live agent's claims.
  [[nodiscard]] const std::vector<Claim>& claims() const {
    return nodes_.begin()->second.agent->claims();
  }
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
      out += n.agent->complete() ? " complete" : " incomplete";
      for (const Claim& c : n.agent->claims()) out += " " + c.task + ":" + c.agent;
      out += "\n";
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

  FleetSetup setup_;
  TaskBook book_;
  PointMassCostModel model_;
  std::mt19937 rng_;
  std::map<std::string, Node> nodes_;
  int round_ = 0;
};

}  // namespace csl::ccs::testing
