#pragma once
// The distributed protocol as the vehicle processes run it over DDS (docs/DDS.md), for
// the tests of plan consensus and of the greedy consensus: every agent has its own book
// of task definitions (its own copy of the Task_State, which reaches the vehicles at
// different times), the agents' rounds are not in lock-step, and a message may be lost,
// delayed, reordered or delivered twice. The in-process tests (distributed_test.cpp)
// share one book and run in lock-step.
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "instances.h"
#include "sim/ccs/protocol_agent.h"

namespace csl::ccs::testing {

// A fleet of agents as the vehicle processes are: each with its own book, which it reads
// from the Task_State some rounds after the others (or before); rounds not in lock-step
// (an agent skips a round with probability `skip`); each message lost with probability
// `loss`, delayed 1 + 0..`jitter` rounds, and its reader holds only the latest of each
// sender (DDS's KEEP_LAST 1: a newer sample overwrites one not read yet); and now and then
// a message delivered twice or an older one delivered after a newer one.
class AsyncFleet {
 public:
  struct Options {
    int agents = 3;
    double loss = 0.3;
    int jitter = 2;
    double skip = 0.3;
    double duplicate = 0.1;
    double stale = 0.1;
    int book_lag = 20;  // the Task_State reaches each agent 0..book_lag rounds late
    AllocatorKind allocator = AllocatorKind::Improved;
    double lease_seconds = 60;  // a peer not heard for this long has left (240 rounds)
    std::set<std::pair<int, int>> cut;  // (from, to): every message of one to the other lost
  };
  AsyncFleet(Options options, unsigned seed) : options_(options), rng_(seed) {
    for (int i = 0; i < options_.agents; ++i) {
      auto node = std::make_unique<Node>();
      const Agent agent = this->agent(i);
      // As a vehicle process: a peer not heard for the lease (1.5 s at --speed 40) has left.
      ProtocolOptions protocol;
      protocol.allocator = options_.allocator;
      protocol.timeout_factor = 0;
      protocol.timeout_margin_seconds = options_.lease_seconds;
      node->agent = std::make_unique<ProtocolAgent>(
          agent, node->book, model_, protocol, Epoch{-1, {numbered('a', i)}, {}}, 0);
      nodes_.push_back(std::move(node));
    }
  }
  // The engine publishes `tasks`: each agent reads them within book_lag rounds.
  void publish(const TaskBook& tasks) {
    for (auto& n : nodes_) {
      n->arrivals.push_back({round_ + pick(options_.book_lag), tasks});
    }
  }
  void run(int rounds) {
    for (int k = 0; k < rounds; ++k, ++round_) {
      const double now = 0.25 * round_;  // seconds
      for (std::size_t i = 0; i < nodes_.size(); ++i) {
        Node& n = *nodes_[i];
        if (chance(options_.skip)) continue;
        for (auto it = n.arrivals.begin(); it != n.arrivals.end();) {
          if (it->round > round_) {
            ++it;
            continue;
          }
          for (const auto& [id, g] : it->tasks) n.book[id] = g;
          it = n.arrivals.erase(it);
        }
        std::vector<std::string> view;
        for (const auto& [id, g] : n.book) view.push_back(id);
        n.agent->set_tasks(view, now);
        for (auto& [sender, slot] : n.inbox) {
          if (!slot.latest || slot.due > round_) continue;
          n.agent->receive(*slot.latest, now);
          if (slot.older && chance(options_.stale)) n.agent->receive(*slot.older, now);
          slot.older = slot.latest;
          if (!chance(options_.duplicate)) slot.latest.reset();
        }
        n.agent->update(now);
        const auto m = std::make_shared<const AgentMessage>(n.agent->message(now));
        if (m->links != nullptr) relays_ += m->links->relays.size();
        for (std::size_t j = 0; j < nodes_.size(); ++j) {
          if (j == i || chance(options_.loss)) continue;
          if (options_.cut.contains({static_cast<int>(i), static_cast<int>(j)})) continue;
          Slot& slot = nodes_[j]->inbox[m->sender];
          slot.latest = m;  // overwrites one not read yet
          slot.due = round_ + 1 + pick(options_.jitter);
        }
      }
    }
  }
  // Every agent has decided, in one epoch of every agent, and its claims are `tasks`,
  // each once.
  [[nodiscard]] bool agreed_on(const TaskBook& tasks) const {
    for (const auto& n : nodes_) {
      if (!n->agent->complete() || !(n->agent->epoch() == nodes_.front()->agent->epoch())) {
        return false;
      }
      if (n->agent->epoch().members.size() != nodes_.size()) return false;
      std::multiset<std::string> claimed;
      for (const Claim& c : n->agent->claims()) claimed.insert(c.task);
      std::multiset<std::string> want;
      for (const auto& [id, g] : tasks) want.insert(id);
      if (claimed != want) return false;
    }
    return true;
  }
  [[nodiscard]] int round() const { return round_; }
  [[nodiscard]] const ProtocolAgent& node(int i) const { return *nodes_.at(i)->agent; }
  // Relays sent so far, over every message (docs/CCS.md, "A one-way link").
  [[nodiscard]] std::size_t relays() const { return relays_; }
  // From now on every message of agent `from` to agent `to` is lost (a one-way link).
  void cut(int from, int to) { options_.cut.insert({from, to}); }
  // Messages of `from` reach `to` again.
  void mend(int from, int to) { options_.cut.erase({from, to}); }
  // Agent i as the fleet starts it: 3 km apart on the x axis, heading east.
  [[nodiscard]] static Agent agent(int i) {
    return Agent{numbered('a', i), sim::Pose{sim::Vec2(3000.0 * i, 0), 0}, 20, 100};
  }
  [[nodiscard]] const CostModel& model() const { return model_; }
  // The first agent's claims: each agent's tasks in the order it flies them.
  [[nodiscard]] std::map<std::string, std::vector<std::string>> plans() const {
    std::map<std::string, std::vector<std::string>> out;
    for (const Claim& c : nodes_.front()->agent->claims()) out[c.agent].push_back(c.task);
    return out;
  }
  // Each agent's epoch and whether it decided (a failure's message).
  [[nodiscard]] std::string describe() const {
    std::string out;
    for (const auto& n : nodes_) {
      const Epoch& e = n->agent->epoch();
      out += n->agent->id() + ": epoch " + std::to_string(e.number) + " members";
      for (const auto& m : e.members) out += " " + m;
      out += " tasks";
      for (const auto& t : e.tasks) out += " " + t;
      out += n->agent->complete() ? " decided" : " undecided";
      out += " claims " + std::to_string(n->agent->claims().size()) + " book " +
             std::to_string(n->book.size()) + "\n";
    }
    return out;
  }

 private:
  struct Slot {
    std::shared_ptr<const AgentMessage> latest, older;
    int due = 0;
  };
  struct Arrival {
    int round = 0;
    TaskBook tasks;
  };
  struct Node {
    TaskBook book;
    std::unique_ptr<ProtocolAgent> agent;
    std::map<std::string, Slot> inbox;
    std::vector<Arrival> arrivals;
  };
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  int pick(int most) { return std::uniform_int_distribution<int>(0, most)(rng_); }

  Options options_;
  std::mt19937 rng_;
  PointMassCostModel model_;
  std::vector<std::unique_ptr<Node>> nodes_;
  int round_ = 0;
  std::size_t relays_ = 0;
};

}  // namespace csl::ccs::testing
