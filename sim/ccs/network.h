#pragma once
// A simulated broadcast network for the distributed CCS: each message sent in round r
// reaches each other attached node independently with probability 1 - loss, in round
// r + latency (+ a uniform extra delay of 0..jitter rounds). Rounds last round_seconds of
// simulated time. Reproducible: whether a delivery is lost, and its extra delay, are a
// hash of (seed, the message's sequence number, the recipient), so they do not depend on
// the order in which nodes receive.
//
// Scale (docs/CCS.md, "Scale"): a broadcast is kept once, in the list of its send round,
// and not copied per recipient; a recipient reads the lists of the rounds that can be due
// for it, so a round of N nodes costs N^2 cheap checks and no allocation per delivery.
// A round's list is dropped once every node has read past it.
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/ccs/protocol_messages.h"

namespace csl::ccs {

struct NetworkOptions {
  int latency_rounds = 1;  // >= 1
  int jitter_rounds = 0;   // extra delay, uniform in [0, jitter_rounds]
  double loss = 0;         // probability that one delivery is lost, in [0, 1)
  double round_seconds = 0.25;
  std::uint64_t seed = 1;
};

class SimNetwork {
 public:
  explicit SimNetwork(NetworkOptions options);

  void attach(const std::string& node);
  void detach(const std::string& node);  // it no longer sends nor receives
  // Sent in round `round` to every node attached now but the sender. Rounds do not
  // decrease from one call to the next.
  void broadcast(AgentMessage message, int round);
  // Calls visit(const AgentMessage&) for each message due for `node` by round `round`
  // (and not visited before), in send order. Rounds do not decrease for a node.
  template <typename Visit>
  void for_each_due(const std::string& node, int round, Visit&& visit);
  // The same, as a list (tests).
  std::vector<std::shared_ptr<const AgentMessage>> receive(const std::string& node, int round);

  [[nodiscard]] const NetworkOptions& options() const { return options_; }
  // Deliveries (one per message and recipient attached when it was sent) decided so
  // far, and how many of them were lost.
  [[nodiscard]] std::size_t sent() const { return sent_; }
  [[nodiscard]] std::size_t lost() const { return lost_; }

 private:
  struct Sent {
    std::uint64_t sequence = 0;
    int sender = -1;  // node number
    std::shared_ptr<const AgentMessage> message;
  };
  struct RoundList {
    int round = 0;
    std::vector<Sent> sent;
  };
  struct Node {
    int number = 0;
    std::uint64_t first_sequence = 0;  // messages sent before it attached are not its
    int next_round = 0;                // first due round not yet read
  };
  // The extra delay of this delivery, or -1: lost.
  [[nodiscard]] int fate(std::uint64_t sequence, int recipient) const;
  void drop_read_rounds();

  NetworkOptions options_;
  std::map<std::string, Node> nodes_;
  std::deque<RoundList> rounds_;  // increasing send rounds
  std::uint64_t next_sequence_ = 0;
  int next_number_ = 0;
  std::size_t sent_ = 0, lost_ = 0;
};

template <typename Visit>
void SimNetwork::for_each_due(const std::string& node, int round, Visit&& visit) {
  const auto it = nodes_.find(node);
  if (it == nodes_.end()) return;
  Node& n = it->second;
  const int latency = options_.latency_rounds, jitter = options_.jitter_rounds;
  // A message sent in round s is due in s + latency + extra, extra in [0, jitter]: those
  // due in [n.next_round, round] were sent in [n.next_round - latency - jitter, round - latency].
  for (const RoundList& list : rounds_) {
    if (list.round + latency + jitter < n.next_round) continue;
    if (list.round + latency > round) break;
    for (const Sent& s : list.sent) {
      if (s.sender == n.number || s.sequence < n.first_sequence) continue;
      const int extra = jitter == 0 && options_.loss <= 0 ? 0 : fate(s.sequence, n.number);
      const int due = list.round + latency + extra;
      if (extra < 0 || due < n.next_round || due > round) {
        if (extra < 0 && list.round + latency >= n.next_round) {
          ++lost_;  // counted once: when its earliest possible due round is first read
          ++sent_;
        }
        continue;
      }
      ++sent_;
      visit(*s.message);
    }
  }
  n.next_round = round + 1;
}

}  // namespace csl::ccs
