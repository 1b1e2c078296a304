#pragma once
// RAII over the CycloneDDS C API (docs/DDS.md): every entity handle is deleted by its
// owner, a QoS object by its owner, a domain created from our configuration by its owner.
// Errors are returned (an empty object and a message), never thrown.
#include <dds/dds.h>

#include <optional>
#include <string>
#include <utility>

namespace csl::dds {

// The text of a DDS return code ("DDS_RETCODE_ERROR", ...).
std::string error_text(dds_return_t code);

// The GUID, in hex, of the writer `publication` matched with `reader` (the same in every
// reader, across restarts of the reader's process); while the writer is no longer matched
// (it ended), "h" and its local handle in hex.
std::string matched_writer_guid(dds_entity_t reader, dds_instance_handle_t publication);

// One entity handle (participant, topic, reader, writer, domain): deleted with it.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  ~Entity() { reset(); }
  void reset() {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = 0;
  }
  [[nodiscard]] dds_entity_t get() const { return handle_; }
  [[nodiscard]] bool valid() const { return handle_ > 0; }

 private:
  dds_entity_t handle_ = 0;
};

// A QoS policy set.
class Qos {
 public:
  Qos() : qos_(dds_create_qos()) {}
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  Qos(Qos&& other) noexcept : qos_(std::exchange(other.qos_, nullptr)) {}
  Qos& operator=(Qos&&) = delete;
  ~Qos() {
    if (qos_ != nullptr) dds_delete_qos(qos_);
  }
  [[nodiscard]] dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

// A domain with its configuration (CycloneDDS XML) and one participant in it. A process
// has one, for its whole life.
class Participant {
 public:
  // config_xml: the CycloneDDS configuration (dds/config.h); empty: CycloneDDS's own
  // (CYCLONEDDS_URI). Null with `error` when the domain or the participant cannot be made.
  static std::optional<Participant> open(int domain_id, const std::string& config_xml,
                                         std::string& error);
  [[nodiscard]] dds_entity_t get() const { return participant_.get(); }

 private:
  Participant() = default;
  Entity domain_;  // deleted last: declared first
  Entity participant_;
};

// A topic of type `descriptor` named `name` in the participant.
std::optional<Entity> make_topic(const Participant& participant,
                                 const dds_topic_descriptor_t& descriptor, const std::string& name,
                                 const Qos& qos, std::string& error);

}  // namespace csl::dds
