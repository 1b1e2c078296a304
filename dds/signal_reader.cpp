#include "dds/signal_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <ostream>

#include "dds/signal_message.h"
#include "dds/topics.h"

namespace csl::dds {

std::unique_ptr<SignalReader> SignalReader::open(const Participant& participant, std::ostream* log,
                                                 std::string& error) {
  auto reader = Reader<SignalMsg>::open(participant, kSignalType, kSignalTopic, signal_qos(), error);
  if (!reader) return nullptr;
  return std::unique_ptr<SignalReader>(new SignalReader(std::move(*reader), log));
}

std::string SignalReader::key_of(const std::vector<Taken>& taken) {
  std::string key;
  for (const Taken& t : taken) {
    if (!key.empty()) key += ';';
    key += fmt::format("{}={}", t.writer, t.stamp);
  }
  return key;
}

std::vector<SignalReader::Taken> SignalReader::taken_of(const std::string& key) {
  std::vector<Taken> out;
  std::size_t at = 0;
  while (at < key.size()) {
    std::size_t end = key.find(';', at);
    if (end == std::string::npos) end = key.size();
    const std::string_view entry(key.data() + at, end - at);
    const std::size_t eq = entry.find('=');
    std::int64_t stamp = 0;
    if (eq != std::string_view::npos && eq > 0) {
      const char* first = entry.data() + eq + 1;
      const char* last = entry.data() + entry.size();
      const auto [ptr, ec] = std::from_chars(first, last, stamp);
      if (ec == std::errc() && ptr == last) out.push_back({std::string(entry.substr(0, eq)), stamp});
    }
    at = end + 1;
  }
  return out;
}

void SignalReader::resume(const std::map<std::string, std::string>& last_keys) {
  for (const auto& [name, key] : last_keys) taken_[name] = taken_of(key);
}

// The writer's GUID (matched_writer_guid: the same in every reader, across restarts of the
// engine); while the writer is no longer matched (it ended), its local handle, which can
// be sent no sample again (not kept, so the GUID is taken if it is matched later).
std::string SignalReader::writer_of(dds_instance_handle_t publication) {
  if (auto it = writers_.find(publication); it != writers_.end()) return it->second;
  std::string guid = matched_writer_guid(reader_.get(), publication);
  if (guid.starts_with('h')) return guid;
  return writers_[publication] = std::move(guid);
}

std::vector<runtime::SignalUpdate> SignalReader::poll(double now) {
  (void)now;
  std::vector<runtime::SignalUpdate> out;
  reader_.take([&](const SignalMsg& sample, const dds_sample_info_t& info) {
    if (!info.valid_data) return;  // a writer that left: its signals stay as they are
    const SignalWire signal = decode(sample);
    if (auto bad = signal_wire_error(signal)) {
      if (log_ != nullptr) {
        *log_ << fmt::format("cslrun: refused a signal over DDS: {}\n", *bad) << std::flush;
      }
      return;
    }
    const std::string writer = writer_of(info.publication_handle);
    std::vector<Taken>& taken = taken_[signal.name];
    auto mine = std::find_if(taken.begin(), taken.end(),
                             [&](const Taken& t) { return t.writer == writer; });
    if (mine != taken.end()) {
      if (info.source_timestamp <= mine->stamp) return;  // taken before a restart
      taken.erase(mine);
    }
    taken.push_back({writer, info.source_timestamp});
    if (taken.size() > kMaxWritersPerSignal) taken.erase(taken.begin());
    runtime::SignalUpdate update = signal_update_of(signal);
    update.key = key_of(taken);
    out.push_back(std::move(update));
  });
  return out;
}

}  // namespace csl::dds
