// Plan consensus as the vehicle processes run it over DDS (docs/DDS.md): every agent has
// its own book of task definitions (its own copy of the Task_State, which reaches the
// vehicles at different times), the agents' rounds are not in lock-step, and a message
// may be lost, delayed, reordered or delivered twice. The in-process tests
// (distributed_test.cpp) share one book and run in lock-step.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <optional>
#include <random>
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

// One round of a vehicle: its open tasks, what it heard, update, its message.
AgentMessage vehicle_round(ProtocolAgent& agent, const std::vector<std::string>& open,
                           const std::optional<AgentMessage>& heard, int round) {
  agent.set_tasks(open, round);
  if (heard) agent.receive(*heard, round);
  agent.update(round);
  return agent.message(round);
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
  };
  AsyncFleet(Options options, unsigned seed) : options_(options), rng_(seed) {
    const auto initial = std::make_shared<const Epoch>(Epoch{-1, {}, {}});
    for (int i = 0; i < options_.agents; ++i) {
      auto node = std::make_unique<Node>();
      const double x = 3000.0 * i;
      // As a vehicle process: a peer not heard for the lease (1.5 s at --speed 40) has left.
      ProtocolOptions protocol;
      protocol.timeout_factor = 0;
      protocol.timeout_margin_seconds = 60;
      node->agent = std::make_unique<ProtocolAgent>(
          Agent{testing::numbered('a', i), sim::Pose{sim::Vec2(x, 0), 0}, 20, 100}, node->book,
          model_, protocol, Epoch{-1, {testing::numbered('a', i)}, {}}, 0);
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
        for (std::size_t j = 0; j < nodes_.size(); ++j) {
          if (j == i || chance(options_.loss)) continue;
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
};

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
