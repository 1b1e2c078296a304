#include "sim/ccs/network.h"

#include <algorithm>
#include <limits>

namespace csl::ccs {
namespace {

// splitmix64's finaliser: a well-mixed 64-bit hash.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace

SimNetwork::SimNetwork(NetworkOptions options) : options_(options) {
  options_.latency_rounds = std::max(1, options_.latency_rounds);
  options_.jitter_rounds = std::max(0, options_.jitter_rounds);
}

void SimNetwork::attach(const std::string& node) {
  const int first_round = rounds_.empty() ? 0 : rounds_.back().round;
  nodes_.try_emplace(node, Node{next_number_++, next_sequence_, first_round});
}

void SimNetwork::detach(const std::string& node) { nodes_.erase(node); }

int SimNetwork::fate(std::uint64_t sequence, int recipient) const {
  const std::uint64_t h =
      mix(mix(options_.seed ^ mix(sequence)) ^ static_cast<std::uint64_t>(recipient));
  const double unit = static_cast<double>(h >> 11) * 0x1.0p-53;  // [0, 1)
  if (unit < options_.loss) return -1;
  if (options_.jitter_rounds == 0) return 0;
  return static_cast<int>(mix(h) % static_cast<std::uint64_t>(options_.jitter_rounds + 1));
}

void SimNetwork::broadcast(AgentMessage message, int round) {
  const auto sender = nodes_.find(message.sender);
  if (sender == nodes_.end()) return;
  if (rounds_.empty() || rounds_.back().round != round) {
    drop_read_rounds();
    rounds_.push_back(RoundList{round, {}});
  }
  rounds_.back().sent.push_back(Sent{next_sequence_++, sender->second.number,
                                     std::make_shared<const AgentMessage>(std::move(message))});
}

void SimNetwork::drop_read_rounds() {
  int oldest_unread = std::numeric_limits<int>::max();
  for (const auto& [id, n] : nodes_) oldest_unread = std::min(oldest_unread, n.next_round);
  const int reach = options_.latency_rounds + options_.jitter_rounds;
  while (!rounds_.empty() && rounds_.front().round + reach < oldest_unread) rounds_.pop_front();
}

std::vector<std::shared_ptr<const AgentMessage>> SimNetwork::receive(const std::string& node,
                                                                     int round) {
  std::vector<std::shared_ptr<const AgentMessage>> out;
  // The visitor sees the message by reference; find its shared object to return it.
  std::vector<const AgentMessage*> seen;
  for_each_due(node, round, [&](const AgentMessage& m) { seen.push_back(&m); });
  for (const AgentMessage* m : seen) {
    for (const RoundList& list : rounds_) {
      for (const Sent& s : list.sent) {
        if (s.message.get() == m) out.push_back(s.message);
      }
    }
  }
  return out;
}

}  // namespace csl::ccs
