#include "sim/ccs/network.h"

#include <algorithm>

namespace csl::ccs {

SimNetwork::SimNetwork(NetworkOptions options) : options_(options), rng_(options.seed) {
  options_.latency_rounds = std::max(1, options_.latency_rounds);
  options_.jitter_rounds = std::max(0, options_.jitter_rounds);
}

void SimNetwork::attach(const std::string& node) { inboxes_.try_emplace(node); }

void SimNetwork::detach(const std::string& node) { inboxes_.erase(node); }

void SimNetwork::broadcast(AgentMessage message, int round) {
  if (!inboxes_.contains(message.sender)) return;
  const auto shared = std::make_shared<const AgentMessage>(std::move(message));
  std::uniform_real_distribution<double> unit(0, 1);
  std::uniform_int_distribution<int> jitter(0, options_.jitter_rounds);
  // The same draws in the same order (recipients in id order) as when each delivery held
  // its own copy, so a seeded run loses the same messages.
  for (auto& [to, inbox] : inboxes_) {
    if (to == shared->sender) continue;
    ++sent_;
    if (unit(rng_) < options_.loss) {
      ++lost_;
      continue;
    }
    inbox.push_back(Delivery{round + options_.latency_rounds + jitter(rng_), shared});
  }
}

std::vector<std::shared_ptr<const AgentMessage>> SimNetwork::receive(const std::string& node,
                                                                     int round) {
  std::vector<std::shared_ptr<const AgentMessage>> out;
  const auto inbox = inboxes_.find(node);
  if (inbox == inboxes_.end()) return out;
  std::vector<Delivery>& queue = inbox->second;
  for (Delivery& d : queue) {
    if (d.due <= round) out.push_back(std::move(d.message));
  }
  std::erase_if(queue, [](const Delivery& d) { return d.message == nullptr; });
  return out;
}

}  // namespace csl::ccs
