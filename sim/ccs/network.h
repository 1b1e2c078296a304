#pragma once
// A simulated broadcast network for the distributed CCS: each message sent in round r
// reaches each other attached node independently with probability 1 - loss, in round
// r + latency (+ a uniform extra delay of 0..jitter rounds). One seeded RNG per network,
// so a run is reproducible. Rounds last round_seconds of simulated time. A broadcast is
// kept once, shared by the deliveries to every recipient (each a pointer and a round).
#include <cstdint>
#include <map>
#include <memory>
#include <random>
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
  // Sent in round `round` to every attached node but the sender.
  void broadcast(AgentMessage message, int round);
  // The messages due for `node` by round `round`, in send order; removes them.
  std::vector<std::shared_ptr<const AgentMessage>> receive(const std::string& node, int round);

  [[nodiscard]] const NetworkOptions& options() const { return options_; }
  [[nodiscard]] std::size_t sent() const { return sent_; }
  [[nodiscard]] std::size_t lost() const { return lost_; }

 private:
  struct Delivery {
    int due = 0;
    std::shared_ptr<const AgentMessage> message;
  };
  NetworkOptions options_;
  std::mt19937_64 rng_;
  std::map<std::string, std::vector<Delivery>> inboxes_;  // attached nodes, send order
  std::size_t sent_ = 0, lost_ = 0;
};

}  // namespace csl::ccs
