#pragma once
// Two protocol agents in lock-step for the protocol tests: every round each hears the
// other's message of that round, then both update. (tests/sim_ccs/consensus_async_fleet.h
// runs them as DDS delivers instead.)
#include <optional>
#include <string>
#include <vector>

#include "sim/ccs/protocol_agent.h"

namespace csl::ccs::testing {

// Rounds of two agents that hear each other every round, one second apart.
inline void exchange(ProtocolAgent& a, ProtocolAgent& b, int& round, int rounds) {
  for (int k = 0; k < rounds; ++k, ++round) {
    const AgentMessage ma = a.message(round), mb = b.message(round);
    a.receive(mb, round);
    b.receive(ma, round);
    a.update(round);
    b.update(round);
  }
}

// One round of a vehicle: its open tasks, what it heard, update, its message.
inline AgentMessage vehicle_round(ProtocolAgent& agent, const std::vector<std::string>& open,
                                  const std::optional<AgentMessage>& heard, int round) {
  agent.set_tasks(open, round);
  if (heard) agent.receive(*heard, round);
  agent.update(round);
  return agent.message(round);
}

}  // namespace csl::ccs::testing
