#pragma once
// A run of the distributed CCS protocol over a SimNetwork: the agents, the network and
// the round clock, for tests, benchmarks and the fleet simulator. Each round every live
// agent receives what is due, updates, and broadcasts one message.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/ccs/network.h"
#include "sim/ccs/protocol_agent.h"

namespace csl::ccs {

class DistributedCcs {
 public:
  // The agents in `initial` start together in epoch 0 with every task of `tasks`.
  DistributedCcs(TaskBook tasks, const CostModel& model, const std::vector<Agent>& initial,
                 ProtocolOptions protocol = {}, NetworkOptions network = {});

  // A new agent joins now: it starts alone (epoch -1) and bids once it hears the others.
  void join(const Agent& agent);
  // The agent stops answering (it left, or failed): detached from the network.
  void silence(const std::string& agent);
  void run_round();
  // Runs rounds until converged() or max_rounds more rounds; true if converged.
  bool run_until_converged(int max_rounds);

  // All live agents are in one epoch whose members are exactly the live agents, with the
  // same complete list of claims.
  [[nodiscard]] bool converged() const;
  [[nodiscard]] int round() const { return round_; }
  [[nodiscard]] double now() const { return round_ * network_.options().round_seconds; }
  // The plans (task ids in order) as the first live agent sees them.
  [[nodiscard]] std::map<std::string, std::vector<std::string>> plans() const;
  [[nodiscard]] const std::vector<Claim>& claims() const;
  [[nodiscard]] const SimNetwork& network() const { return network_; }

 private:
  TaskBook tasks_;
  const CostModel& model_;
  ProtocolOptions protocol_;
  SimNetwork network_;
  std::vector<std::unique_ptr<ProtocolAgent>> agents_;  // live agents
  int round_ = 0;
};

}  // namespace csl::ccs
