#pragma once
// The engine's reader of external signals over DDS (docs/DDS.md, "Signals"): a signal
// source (runtime/engine/signal_source.h) that takes the samples of rt/csl/signal waiting
// in its DDS reader each time the engine polls it, on the engine's thread (the DDS
// reader's history is the queue: KEEP_LAST 1 per signal name, so between two cycles a
// signal's latest change is kept). Each sample is checked (signal_message.h) and refused
// with its reason on `log`, or delivered with the source "dds" or "dds:SOURCE".
//
// Restarts: the topic is TRANSIENT_LOCAL, so a restarted engine is sent again the latest
// change of each signal by every writer still running. Each update's journal key lists,
// for its signal, the last sample taken from each writer (its GUID and the writer's
// source timestamp, compared only with that same writer's); resume() reads it back, and a
// sample not newer than the last one taken from its writer is skipped.
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dds/codec.h"
#include "dds/endpoint.h"
#include "runtime/engine/signal_source.h"

namespace csl::dds {

// The writers remembered per signal for a restart (the most recent ones): a writer beyond
// them whose sample is still kept would be delivered again after a restart.
inline constexpr std::size_t kMaxWritersPerSignal = 16;

class SignalReader final : public runtime::SignalSource {
 public:
  // A reader of rt/csl/signal in `participant` (which must outlive it); null with `error`.
  static std::unique_ptr<SignalReader> open(const Participant& participant, std::ostream* log,
                                            std::string& error);

  [[nodiscard]] std::string name() const override { return "dds"; }
  void resume(const std::map<std::string, std::string>& last_keys) override;
  std::vector<runtime::SignalUpdate> poll(double now) override;
  // The last sample of a signal taken from one writer.
  struct Taken {
    std::string writer;      // the writer's GUID, in hex
    std::int64_t stamp = 0;  // the writer's source timestamp, nanoseconds
  };
  // The journal key of an update: "GUID=STAMP;GUID=STAMP" (oldest first), and back
  // (entries that do not parse are left out).
  static std::string key_of(const std::vector<Taken>& taken);
  static std::vector<Taken> taken_of(const std::string& key);

 private:
  SignalReader(Reader<SignalMsg> reader, std::ostream* log)
      : reader_(std::move(reader)), log_(log) {}
  std::string writer_of(dds_instance_handle_t publication);

  Reader<SignalMsg> reader_;
  std::ostream* log_;
  std::map<dds_instance_handle_t, std::string> writers_;  // publication handle -> GUID
  std::map<std::string, std::vector<Taken>> taken_;       // signal -> the latest per writer
};

}  // namespace csl::dds
