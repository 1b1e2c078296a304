#pragma once
// Typed readers and writers over the C API, and C samples owned by C++: a sample built
// for writing holds its strings and sequences in DDS's allocator and frees them with
// itself (dds_sample_free), so codecs never leak and never free by hand.
#include <dds/dds.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "dds/entity.h"

namespace csl::dds {

// A C sample of type T (a generated struct) whose contents are owned by it.
template <class T>
class OwnedSample {
 public:
  explicit OwnedSample(const dds_topic_descriptor_t& descriptor) : descriptor_(&descriptor) {
    std::memset(&value_, 0, sizeof value_);
  }
  OwnedSample(const OwnedSample&) = delete;
  OwnedSample& operator=(const OwnedSample&) = delete;
  ~OwnedSample() { dds_sample_free(&value_, descriptor_, DDS_FREE_CONTENTS); }
  T& operator*() { return value_; }
  T* operator->() { return &value_; }
  [[nodiscard]] const T& value() const { return value_; }

 private:
  const dds_topic_descriptor_t* descriptor_;
  T value_;
};

// A string in DDS's allocator, for a field of a sample being built.
inline char* dup(const std::string& s) { return dds_string_dup(s.c_str()); }

// Sizes a sequence field (`_buffer` in DDS's allocator, zeroed) to n elements.
template <class Sequence>
void resize(Sequence& sequence, std::size_t n) {
  using Element = std::remove_pointer_t<decltype(sequence._buffer)>;
  sequence._length = static_cast<std::uint32_t>(n);
  sequence._maximum = static_cast<std::uint32_t>(n);
  sequence._release = true;
  sequence._buffer = n == 0 ? nullptr : static_cast<Element*>(dds_alloc(n * sizeof(Element)));
  if (n != 0) std::memset(sequence._buffer, 0, n * sizeof(Element));
}

inline std::string str(const char* s) { return s == nullptr ? std::string() : std::string(s); }

// A writer of C samples of type T.
template <class T>
class Writer {
 public:
  static std::optional<Writer> open(const Participant& participant,
                                    const dds_topic_descriptor_t& descriptor,
                                    const std::string& topic_name, const Qos& qos,
                                    std::string& error) {
    auto topic = make_topic(participant, descriptor, topic_name, qos, error);
    if (!topic) return std::nullopt;
    const dds_entity_t writer = dds_create_writer(participant.get(), topic->get(), qos.get(), nullptr);
    if (writer < 0) {
      error = "cannot create a DDS writer on " + topic_name + ": " + error_text(writer);
      return std::nullopt;
    }
    return Writer(std::move(*topic), Entity(writer), descriptor);
  }
  [[nodiscard]] const dds_topic_descriptor_t& descriptor() const { return *descriptor_; }
  // False if DDS refused the sample (not for a sample lost on the way).
  bool write(const T& sample) { return dds_write(writer_.get(), &sample) >= 0; }
  // Unregisters the instance of this key (its readers see NOT_ALIVE_NO_WRITERS at once).
  void unregister(const T& key_sample) { dds_unregister_instance(writer_.get(), &key_sample); }
  [[nodiscard]] dds_entity_t get() const { return writer_.get(); }
  // Subscriptions matched so far.
  [[nodiscard]] std::uint32_t matched() const {
    dds_publication_matched_status_t status{};
    if (dds_get_publication_matched_status(writer_.get(), &status) < 0) return 0;
    return status.current_count;
  }

 private:
  Writer(Entity topic, Entity writer, const dds_topic_descriptor_t& descriptor)
      : topic_(std::move(topic)), writer_(std::move(writer)), descriptor_(&descriptor) {}
  Entity topic_;
  Entity writer_;
  const dds_topic_descriptor_t* descriptor_;
};

// A reader of C samples of type T. take/read hand every sample (with its info) to a
// callback while the samples are on loan, then return the loan.
template <class T>
class Reader {
 public:
  static std::optional<Reader> open(const Participant& participant,
                                    const dds_topic_descriptor_t& descriptor,
                                    const std::string& topic_name, const Qos& qos,
                                    std::string& error) {
    auto topic = make_topic(participant, descriptor, topic_name, qos, error);
    if (!topic) return std::nullopt;
    const dds_entity_t reader = dds_create_reader(participant.get(), topic->get(), qos.get(), nullptr);
    if (reader < 0) {
      error = "cannot create a DDS reader on " + topic_name + ": " + error_text(reader);
      return std::nullopt;
    }
    return Reader(std::move(*topic), Entity(reader));
  }
  using Visit = std::function<void(const T& sample, const dds_sample_info_t& info)>;
  // Takes every sample waiting (removed from the reader).
  std::size_t take(const Visit& visit) { return drain(visit, true); }
  // Reads every sample kept (left in the reader; KEEP_LAST 1 per key: the latest of each).
  std::size_t read(const Visit& visit) { return drain(visit, false); }
  [[nodiscard]] dds_entity_t get() const { return reader_.get(); }

 private:
  Reader(Entity topic, Entity reader) : topic_(std::move(topic)), reader_(std::move(reader)) {}
  std::size_t drain(const Visit& visit, bool take) {
    // A read returns the kept samples in one batch: at most kMaxKept (one per vehicle).
    constexpr std::size_t kBatch = 64, kMaxKept = 4096;
    const std::size_t batch = take ? kBatch : kMaxKept;
    std::vector<void*> samples(batch, nullptr);
    std::vector<dds_sample_info_t> infos(batch);
    std::size_t total = 0;
    for (;;) {
      const auto max = static_cast<std::uint32_t>(batch);
      const dds_return_t n =
          take ? dds_take(reader_.get(), samples.data(), infos.data(), max, max)
               : dds_read(reader_.get(), samples.data(), infos.data(), max, max);
      if (n <= 0) return total;
      for (dds_return_t i = 0; i < n; ++i) {
        if (infos[i].valid_data) visit(*static_cast<const T*>(samples[i]), infos[i]);
        else visit(T{}, infos[i]);  // an instance state change without data
      }
      dds_return_loan(reader_.get(), samples.data(), n);
      total += static_cast<std::size_t>(n);
      // A read of kept samples must not loop over the same ones again.
      if (!take || static_cast<std::size_t>(n) < batch) return total;
      std::fill(samples.begin(), samples.end(), nullptr);
    }
  }
  Entity topic_;
  Entity reader_;
};

}  // namespace csl::dds
