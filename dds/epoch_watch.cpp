#include "dds/epoch_watch.h"

#include <algorithm>

#include "dds/topics.h"

namespace csl::dds {

std::unique_ptr<EpochWatch> EpochWatch::open(int domain, const std::string& config_xml,
                                             std::string& error) {
  auto participant = Participant::open(domain, config_xml, error);
  if (!participant) return nullptr;
  auto reader = Reader<AgentMessageMsg>::open(*participant, kAgentMessageType,
                                              kAgentMessageTopic, agent_message_qos(), error);
  if (!reader) return nullptr;
  return std::unique_ptr<EpochWatch>(new EpochWatch(std::move(*participant), std::move(*reader)));
}

EpochWatch::EpochWatch(Participant participant, Reader<AgentMessageMsg> reader)
    : participant_(std::move(participant)), reader_(std::move(reader)) {}

bool EpochWatch::share_an_epoch(const std::vector<std::string>& vehicles) {
  reader_.take([&](const AgentMessageMsg& msg, const dds_sample_info_t& info) {
    if (!info.valid_data) return;
    std::vector<std::string> members;
    for (std::uint32_t i = 0; i < msg.epoch_members._length; ++i) {
      members.push_back(str(msg.epoch_members._buffer[i]));
    }
    std::sort(members.begin(), members.end());
    members_[str(msg.sender)] = std::move(members);
  });
  for (const std::string& v : vehicles) {
    const auto it = members_.find(v);
    if (it == members_.end() || it->second != vehicles) return false;
  }
  return true;
}

}  // namespace csl::dds
