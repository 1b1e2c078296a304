#pragma once
// Listens to the vehicles' protocol messages (rt/csl/ccs/agent_message) to tell whether
// a set of vehicles has heard each other: every one's latest message names exactly them
// as its epoch's members. A vehicle that has heard no other plans alone (docs/DDS.md,
// "Start-up"), so whoever starts the engine after the vehicles and wants their joint
// allocation from the first task waits for this (cslexp table2 --transport dds, tests).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dds/codec.h"
#include "dds/endpoint.h"
#include "dds/entity.h"

namespace csl::dds {

class EpochWatch {
 public:
  // Its own participant in `domain`, with `config_xml` (dds/config.h; "" when this
  // process has a participant in that domain already: it has its configuration).
  static std::unique_ptr<EpochWatch> open(int domain, const std::string& config_xml,
                                          std::string& error);
  // Reads the messages that arrived; true when every one of `vehicles` (sorted ids)
  // has `vehicles` as its epoch's members.
  bool share_an_epoch(const std::vector<std::string>& vehicles);

 private:
  EpochWatch(Participant participant, Reader<AgentMessageMsg> reader);
  Participant participant_;
  Reader<AgentMessageMsg> reader_;
  std::map<std::string, std::vector<std::string>> members_;  // by sender
};

}  // namespace csl::dds
