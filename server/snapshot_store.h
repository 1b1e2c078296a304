#pragma once
// What the operator server knows of the run: the engine publishes into it once per cycle
// (runtime/engine/state_observer.h) and request threads read from it. Every reader gets
// an immutable Snapshot (a shared_ptr swapped under a mutex held for nothing else), so no
// client, slow or hung, can hold a Publisher cycle up: the engine's side copies what
// changed and returns. A snapshot shares every piece the cycle did not change with the
// one before it: the state is copied only in a cycle that changed the controller, tasks
// or tokens, the Resource_State only when one came in, and the four documents are the
// engine's own immutable texts (outputs.h), never copied.
//
// Beside the snapshot it keeps, bounded: the event ring the SSE stream replays from (also
// immutable and handed over the same way, streams woken by a ChangeSignal, so the engine
// never waits for a stream), each vehicle's recent track (for fleet.kml; handed over with
// each vehicles event), and the ledger of patches submitted through the server (author,
// submission time, outcome).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "runtime/core/csl_state.h"
#include "runtime/engine/state_observer.h"
#include "server/change_signal.h"
#include "server/published.h"

namespace csl::server {

// Canonical XML, as in --out: the engine's texts, shared (never null in a published
// snapshot).
using Documents = runtime::DocumentTexts;

struct Snapshot {
  std::int64_t cycle = -1;
  double time = 0;
  std::int64_t next_rpl = 1;
  // The controller, tasks and tokens; shared while they do not change. Its resources()
  // are those of the last cycle that changed the state: read `resources` instead.
  std::shared_ptr<const runtime::CslState> state;
  std::shared_ptr<const ir::ResourceState> resources;  // the latest Resource_State
  Documents documents;
  // The engine's cycle timers (GET /api/v1/metrics), read when a request asks: the
  // engine's thread computes no summary for the server.
  std::shared_ptr<const runtime::CycleTimer> cycle_timer, cycle_cpu_timer;
};

struct TrackPoint {
  double lat = 0, lon = 0, alt = 0;  // degrees, metres
  double time = 0;                   // the run's time of the report
};

struct Event {
  std::int64_t id = 0;
  std::string type;  // "cycle", "vehicles", "resync"
  std::string data;  // JSON
};

struct PatchEntry {
  std::int64_t number = 0;
  std::string author;
  double submitted = 0;  // the run's time when it was submitted
  std::string status = "pending";  // pending | applied | rejected
  std::string diagnostics;         // clang-style text, as journaled
  std::optional<std::int64_t> cycle;
  std::optional<double> time;      // when it was applied or rejected
};

struct StoreLimits {
  std::size_t events = 1024;        // events kept for Last-Event-ID replay
  std::size_t track_points = 600;   // per vehicle, for fleet.kml
  double vehicle_event_seconds = 0.5;  // vehicle positions at most 2 Hz (wall clock)
};

class SnapshotStore final : public runtime::StateObserver {
 public:
  explicit SnapshotStore(StoreLimits limits = {}) : limits_(limits) {}

  // The engine's side (its thread).
  void published(const runtime::CycleView& view) override;
  // The author of patch N, for the journal (EngineConfig::patch_author).
  std::string author_of(std::int64_t number);

  [[nodiscard]] std::shared_ptr<const Snapshot> latest() const;

  // Keeps who submitted which number in `path` too (one JSON line each, fsync'ed), so a
  // patch accepted before a crash is journaled with its author after the restart. Reads
  // the lines already there; false with `error` if the file cannot be read.
  bool keep_authors_in(const std::string& path, std::string& error);

  // Patches. Submission runs `write` (which returns the number it wrote, or nullopt), one
  // submission at a time, and records N's author before the engine can ask for it: while
  // `write` runs, author_of() of a number with no author yet waits for it to return (the
  // file may be the one being linked). The engine's thread never waits for the author
  // line's fsync, nor for a write the number it asks about is not part of unless that
  // write is in flight (docs/SERVER.md).
  template <class Write>
  std::optional<std::int64_t> submit(const std::string& author, double now, Write&& write) {
    std::lock_guard submitting(submit_mutex_);
    {
      std::lock_guard lock(ledger_mutex_);
      writing_ = true;
    }
    std::optional<std::int64_t> number = write();
    {
      std::lock_guard lock(ledger_mutex_);
      writing_ = false;
      if (number) {
        PatchEntry& entry = patches_[*number];
        entry.number = *number;
        entry.author = author;
        entry.submitted = now;
      }
    }
    written_.notify_all();
    if (number) log_author(*number, author);
    return number;
  }
  [[nodiscard]] std::vector<PatchEntry> patches() const;
  [[nodiscard]] std::optional<PatchEntry> patch(std::int64_t number) const;

  // Events after `last_id`; nullopt when some of them have left the ring, or `last_id`
  // was never given (a client from before a restart): send resync.
  [[nodiscard]] std::optional<std::vector<Event>> events_after(std::int64_t last_id) const;
  // Waits until an event after `last_id` exists or `timeout_ms` passed.
  void wait_for_event(std::int64_t last_id, int timeout_ms) const;
  [[nodiscard]] std::int64_t last_event_id() const;
  // Wakes every waiting stream (at shutdown) and the relay.
  void wake_all() {
    published_.notify_all();
    events_changed_.notify_all();
  }
  // Run by one server thread until `stop`: wakes the streams for the engine, which then
  // wakes only this thread when it publishes events. Waking hundreds of stream threads
  // from the engine's thread got it preempted by them in the middle of its cycle (on two
  // cores); without a relay running the engine wakes the streams itself.
  void relay_events(const std::atomic<bool>& stop);

  struct Track {
    std::string vehicle;
    std::deque<TrackPoint> points;
    double distance = 0;  // metres flown since the server first saw it (every report, not only the kept points)
    double reported = 0;  // the run's time of its last report that changed its record
  };
  [[nodiscard]] std::vector<Track> tracks() const;

 private:
  // The events kept for replay, immutable once published: ids consecutive, the last
  // next_id - 1.
  struct EventRing {
    std::vector<std::shared_ptr<const Event>> events;
    std::int64_t next_id = 1;
  };
  // Publishes a ring with `fresh` appended (their ids given here) and wakes the streams.
  void push_events(std::vector<Event> fresh);
  void record_patch(const runtime::PatchRecord& record);
  // Updates the tracks; the vehicles event to send, if one is due.
  std::optional<Event> record_positions(const ir::ResourceState& resources, double time);
  void log_author(std::int64_t number, const std::string& author);

  StoreLimits limits_;
  Published<Snapshot> snapshot_;
  std::shared_ptr<const Snapshot> engine_snapshot_;  // the engine's thread's last one

  std::mutex submit_mutex_;  // one submission at a time (held across its write and fsync)
  mutable std::mutex ledger_mutex_;  // the ledger below; never held across a write or fsync
  std::condition_variable written_;  // a submission's write returned
  bool writing_ = false;
  std::map<std::int64_t, PatchEntry> patches_;
  std::string authors_path_;
  std::map<std::int64_t, std::string> logged_authors_;  // from earlier runs

  Published<EventRing> events_;
  std::shared_ptr<const EventRing> engine_events_ = std::make_shared<const EventRing>();
  ChangeSignal events_changed_;  // the streams wait on it
  ChangeSignal published_;       // the relay waits on it
  std::atomic<bool> relayed_{false};
  // The engine's thread's alone; a copy is published with each vehicles event.
  std::map<std::string, Track> tracks_;
  Published<std::vector<Track>> published_tracks_;
  std::map<std::string, ir::ResourceRecord> last_records_;  // each vehicle's last report
  double last_vehicle_event_ = -1e300;  // steady-clock seconds
};

}  // namespace csl::server
