#include "sim/ccs/network.h"

#include <algorithm>

namespace csl::ccs {

SimNetwork::SimNetwork(NetworkOptions options) : options_(options), rng_(options.seed) {
  options_.latency_rounds = std::max(1, options_.latency_rounds);
  options_.jitter_rounds = std::max(0, options_.jitter_rounds);
}

void SimNetwork::attach(const std::string& node) { nodes_.insert(node); }

void SimNetwork::detach(const std::string& node) {
  nodes_.erase(node);
  std::erase_if(in_flight_, [&](const InFlight& m) { return m.to == node; });
}

void SimNetwork::broadcast(const AgentMessage& message, int round) {
  if (!nodes_.contains(message.sender)) return;
  std::uniform_real_distribution<double> unit(0, 1);
  std::uniform_int_distribution<int> jitter(0, options_.jitter_rounds);
  for (const std::string& to : nodes_) {
    if (to == message.sender) continue;
    ++sent_;
    if (unit(rng_) < options_.loss) {
      ++lost_;
      continue;
    }
    in_flight_.push_back(InFlight{round + options_.latency_rounds + jitter(rng_), to, message});
  }
}

std::vector<AgentMessage> SimNetwork::receive(const std::string& node, int round) {
  std::vector<AgentMessage> out;
  auto due = [&](const InFlight& m) { return m.to == node && m.due <= round; };
  for (InFlight& m : in_flight_) {
    if (due(m)) out.push_back(std::move(m.message));
  }
  std::erase_if(in_flight_, due);
  return out;
}

}  // namespace csl::ccs
