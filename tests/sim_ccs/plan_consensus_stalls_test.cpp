// Plan consensus under the timing that CPU starvation gives the vehicle processes
// (docs/DDS.md, "Allocators": the Table II hang whose epochs were replaced without end):
// an agent stalled for up to most of the lease, one much slower than the others, rounds
// in a different order each time, the Task_State read at different rounds (each
// publication reaching each agent up to 200 rounds late, in order, as a reliable writer
// delivers), messages lost, delayed and read as DDS keeps them (the latest arrived of
// each sender; an older one arriving after it is dropped). Rounds of 0.4 s and a lease of
// 60 s, as at --speed 40.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "instances.h"
#include "sim/ccs/protocol_agent.h"

namespace csl::ccs {
namespace {

using testing::numbered;

class StarvedFleet {
 public:
  struct Options {
    double loss = 0;
    int jitter = 0;             // a message arrives 1 + 0..jitter rounds after it is sent
    bool shuffle = false;       // the agents' rounds in a new order every round
    int book_lag = 0;           // a Task_State reaches each agent 0..book_lag rounds late
    double skip = 0;            // each agent skips a round with this chance
    double stall_start = 0;     // each round, the chance that an agent stalls
    int stall_max = 0;          // for 1..stall_max rounds
    int slow = -1;              // an agent that also skips rounds with `slow_skip`
    double slow_skip = 0;
    int never_reads = -1;       // an agent whose Task_State never comes
  };
  StarvedFleet(Options options, unsigned seed) : o_(options), rng_(seed) {
    for (int i = 0; i < 3; ++i) {
      auto n = std::make_unique<Node>();
      ProtocolOptions p;
      p.timeout_factor = 0;
      p.timeout_margin_seconds = 60;  // the lease, 1.5 s at --speed 40
      n->agent = std::make_unique<ProtocolAgent>(
          Agent{numbered('a', i), sim::Pose{sim::Vec2(3000.0 * i, 0), 0}, 20, 100}, n->book,
          model_, p, Epoch{-1, {numbered('a', i)}, {}}, 0);
      nodes_.push_back(std::move(n));
    }
  }
  // The engine adds `tasks` to its Task_State and writes it (the whole state).
  void publish(const TaskBook& tasks) {
    TaskBook all = states_.empty() ? TaskBook{} : states_.back();
    for (const auto& [id, g] : tasks) all[id] = g;
    states_.push_back(std::move(all));
    std::vector<int> at;
    for (std::size_t i = 0; i < nodes_.size(); ++i) at.push_back(round_ + pick(0, o_.book_lag));
    arrivals_.push_back(std::move(at));
  }
  void run(int rounds) {
    for (int k = 0; k < rounds; ++k, ++round_) {
      const double now = 0.4 * round_;
      std::vector<int> order(nodes_.size());
      std::iota(order.begin(), order.end(), 0);
      if (o_.shuffle) std::shuffle(order.begin(), order.end(), rng_);
      for (const int i : order) {
        Node& n = *nodes_[i];
        if (n.stalled_until > round_) continue;
        if (o_.stall_max > 0 && chance(o_.stall_start)) {
          n.stalled_until = round_ + pick(1, o_.stall_max);
          continue;
        }
        if (chance(o_.skip) || (i == o_.slow && chance(o_.slow_skip))) continue;
        read_task_state(n, i);
        std::vector<std::string> view;
        for (const auto& [id, g] : n.book) view.push_back(id);
        n.agent->set_tasks(view, now);
        for (auto& [sender, slot] : n.inbox) {
          std::shared_ptr<const AgentMessage> latest;
          for (auto it = slot.in_flight.begin(); it != slot.in_flight.end();) {
            if (it->first > round_) {
              ++it;
              continue;
            }
            if (it->second->send_time > slot.last_read &&
                (latest == nullptr || it->second->send_time > latest->send_time)) {
              latest = it->second;
            }
            it = slot.in_flight.erase(it);
          }
          if (latest == nullptr) continue;
          slot.last_read = latest->send_time;
          n.agent->receive(*latest, now);
        }
        n.agent->update(now);
        const auto m = std::make_shared<const AgentMessage>(n.agent->message(now));
        for (std::size_t j = 0; j < nodes_.size(); ++j) {
          if (static_cast<int>(j) == i || chance(o_.loss)) continue;
          nodes_[j]->inbox[m->sender].in_flight.emplace_back(round_ + 1 + pick(0, o_.jitter), m);
        }
      }
    }
  }
  // Every agent decided, in one epoch of all three, a plan of every task of `tasks` once.
  [[nodiscard]] bool agreed_on(std::size_t tasks) const {
    for (const auto& n : nodes_) {
      const ProtocolAgent& a = *n->agent;
      if (!a.complete() || !(a.epoch() == nodes_.front()->agent->epoch()) ||
          a.epoch().members.size() != nodes_.size()) {
        return false;
      }
      std::set<std::string> claimed;
      for (const Claim& c : a.claims()) claimed.insert(c.task);
      if (claimed.size() != tasks || a.claims().size() != tasks) return false;
    }
    return true;
  }
  [[nodiscard]] bool any_decided() const {
    return std::any_of(nodes_.begin(), nodes_.end(), [](const auto& n) {
      return n->agent->decided() != nullptr && !n->agent->epoch().tasks.empty();
    });
  }
  [[nodiscard]] std::vector<int> epochs() const {
    std::vector<int> out;
    for (const auto& n : nodes_) out.push_back(n->agent->epoch().number);
    return out;
  }
  [[nodiscard]] int round() const { return round_; }
  // The round by which every agent has read the last Task_State (but one that never does).
  [[nodiscard]] int all_read_by() const {
    int last = 0;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      if (static_cast<int>(i) != o_.never_reads) last = std::max(last, arrivals_.back()[i]);
    }
    return last;
  }

 private:
  struct Slot {
    std::vector<std::pair<int, std::shared_ptr<const AgentMessage>>> in_flight;  // by arrival
    double last_read = -1;
  };
  struct Node {
    TaskBook book;
    std::unique_ptr<ProtocolAgent> agent;
    std::map<std::string, Slot> inbox;
    int read = -1;  // the last Task_State read
    int stalled_until = -1;
  };
  // The latest Task_State that has arrived; a reliable writer's samples arrive in order.
  void read_task_state(Node& n, int i) {
    if (i == o_.never_reads) return;
    int latest = n.read;
    for (int s = n.read + 1; s < static_cast<int>(states_.size()); ++s) {
      if (arrivals_[s][i] <= round_) latest = s;
    }
    if (latest == n.read) return;
    n.book = states_[latest];
    n.read = latest;
  }
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  Options o_;
  std::mt19937 rng_;
  PointMassCostModel model_;
  std::vector<std::unique_ptr<Node>> nodes_;
  std::vector<TaskBook> states_;
  std::vector<std::vector<int>> arrivals_;  // [state][agent]: the round it reaches it
  int round_ = 0;
};

TaskBook task(int i) {
  TaskBook b;
  b[numbered('t', i)] = testing::visit(500.0 * i, i % 2 == 1 ? 1500 : -1500);
  return b;
}

// The Table II batch: four tasks created a few rounds apart, after the vehicles met.
void publish_batch(StarvedFleet& fleet) {
  fleet.run(30);
  for (int t = 0; t < 4; ++t) {
    fleet.publish(task(t));
    fleet.run(12);
  }
}

TEST(PlanConsensusStalls, AgreesOnceEveryAgentHasReadTheTaskStateWhateverItsStallsAndRoundOrder) {
  StarvedFleet::Options base;
  base.shuffle = true;
  base.jitter = 2;
  base.book_lag = 20;
  StarvedFleet::Options stalls = base;  // each agent stalled for most of the time
  stalls.stall_start = 0.05;
  stalls.stall_max = 100;
  StarvedFleet::Options near_lease = base;  // stalls of up to 56 s against the lease's 60
  near_lease.stall_start = 0.02;
  near_lease.stall_max = 140;
  near_lease.loss = 0.3;
  near_lease.skip = 0.3;
  near_lease.book_lag = 200;
  StarvedFleet::Options slow = base;  // one agent runs one round in 50
  slow.slow = 2;
  slow.slow_skip = 0.98;
  slow.loss = 0.3;
  const std::vector<std::pair<const char*, StarvedFleet::Options>> patterns = {
      {"rounds in any order, late Task_State", base},
      {"stalls of up to 100 rounds", stalls},
      {"stalls of up to 140 rounds, loss, skips, Task_State up to 200 rounds late", near_lease},
      {"one agent 50 times slower, loss", slow}};
  for (const auto& [name, options] : patterns) {
    for (unsigned seed = 1; seed <= 50; ++seed) {
      StarvedFleet fleet(options, seed);
      publish_batch(fleet);
      const int read = fleet.all_read_by();
      while (!fleet.agreed_on(4) && fleet.round() < read + 2000) fleet.run(1);
      EXPECT_TRUE(fleet.agreed_on(4)) << name << ", seed " << seed << ": epochs "
                                      << fleet.epochs()[0] << " " << fleet.epochs()[1] << " "
                                      << fleet.epochs()[2];
    }
  }
}

TEST(PlanConsensusStalls, WhileOneAgentsTaskStateDiffersEpochsAreReplacedEveryRoundAndNothingIsDecided) {
  // The guard of docs/CCS.md ("Plan consensus": no proposal in an epoch of other open
  // tasks, and such an epoch is left in the next update) as the Table II hang looked: the
  // epochs climb about one per round, within 1-2 of each other, and no plan is decided.
  StarvedFleet::Options o;
  o.never_reads = 2;
  StarvedFleet fleet(o, 1);
  publish_batch(fleet);
  const int from = fleet.epochs()[0], round = fleet.round();
  for (int k = 0; k < 1000; ++k) {
    fleet.run(1);
    ASSERT_FALSE(fleet.any_decided()) << "round " << fleet.round();
    const std::vector<int> e = fleet.epochs();
    ASSERT_LE(*std::max_element(e.begin(), e.end()) - *std::min_element(e.begin(), e.end()), 2);
  }
  EXPECT_GE(fleet.epochs()[0] - from, fleet.round() - round - 2);
}

}  // namespace
}  // namespace csl::ccs
