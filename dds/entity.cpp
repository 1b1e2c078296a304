#include "dds/entity.h"

#include <fmt/format.h>

namespace csl::dds {

std::string error_text(dds_return_t code) { return dds_strretcode(code); }

std::string matched_writer_guid(dds_entity_t reader, dds_instance_handle_t publication) {
  dds_builtintopic_endpoint_t* endpoint = dds_get_matched_publication_data(reader, publication);
  if (endpoint == nullptr) return fmt::format("h{:x}", publication);
  std::string guid;
  for (unsigned char byte : endpoint->key.v) guid += fmt::format("{:02x}", byte);
  dds_builtintopic_free_endpoint(endpoint);
  return guid;
}

std::optional<Participant> Participant::open(int domain_id, const std::string& config_xml,
                                             std::string& error) {
  Participant p;
  const auto id = static_cast<dds_domainid_t>(domain_id);
  if (!config_xml.empty()) {
    const dds_entity_t domain = dds_create_domain(id, config_xml.c_str());
    if (domain < 0) {
      error = fmt::format("cannot create DDS domain {}: {}", domain_id, error_text(domain));
      return std::nullopt;
    }
    p.domain_ = Entity(domain);
  }
  const dds_entity_t participant = dds_create_participant(id, nullptr, nullptr);
  if (participant < 0) {
    error = fmt::format("cannot join DDS domain {}: {}", domain_id, error_text(participant));
    return std::nullopt;
  }
  p.participant_ = Entity(participant);
  return p;
}

std::optional<Entity> make_topic(const Participant& participant,
                                 const dds_topic_descriptor_t& descriptor, const std::string& name,
                                 const Qos& qos, std::string& error) {
  const dds_entity_t topic =
      dds_create_topic(participant.get(), &descriptor, name.c_str(), qos.get(), nullptr);
  if (topic < 0) {
    error = fmt::format("cannot create DDS topic {}: {}", name, error_text(topic));
    return std::nullopt;
  }
  return Entity(topic);
}

}  // namespace csl::dds
