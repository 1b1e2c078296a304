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
// submission time, outcome), which the engine never locks: authors reach it through a
// mailbox before their files exist, outcomes leave it through an Inbox.
#include <atomic>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/core/csl_state.h"
#include "runtime/engine/rpl_folder.h"
#include "runtime/engine/state_observer.h"
#include "server/change_signal.h"
#include "server/inbox.h"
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

  // The engine's side (its thread). It takes no lock a server thread holds: what it
  // reads and hands over goes through Published mailboxes and an Inbox.
  void published(const runtime::CycleView& view) override;
  // The author of patch N whose file held `text` (EngineConfig::patch_author): the user
  // who submitted that text as N through the server (handed over before N.xml existed,
  // so there is nothing to wait for), else the author authors.jsonl gave N in an earlier
  // run, else none.
  [[nodiscard]] std::string author_of(std::int64_t number, std::string_view text) const;

  [[nodiscard]] std::shared_ptr<const Snapshot> latest() const;

  // Keeps who submitted which number in `path` too (one JSON line each, fsync'ed), so a
  // patch accepted before a crash is journaled with its author after the restart. Reads
  // the lines already there; false with `error` if the file cannot be read. Called before
  // the engine runs (the engine's author_of reads those lines without a lock).
  bool keep_authors_in(const std::string& path, std::string& error);

  // Writes `text` into `folder` as the next free N.xml, N >= at_least, one submission at
  // a time, through RplFolder::submit(): before it links the file as N.xml, N's author
  // and text are handed to the engine; a number another writer took first is given up
  // for the next (its file is not this text, so the engine credits it to no one). Then N
  // enters the ledger and authors.jsonl. Returns N, or nullopt with `error`
  // (docs/SERVER.md, "Authors").
  std::optional<std::int64_t> submit(const std::string& author, double now,
                                     const runtime::RplFolder& folder, const std::string& text,
                                     runtime::SyncMode sync, std::string& error,
                                     std::int64_t at_least = 1);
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
  // The engine's outcomes pushed since, into the ledger (ledger_mutex_ held).
  void take_outcomes() const;
  // Hands the engine the submissions it has not taken yet (submit_mutex_ held).
  void hand_over_pending();
  // Updates the tracks; the vehicles event to send, if one is due.
  std::optional<Event> record_positions(const ir::ResourceState& resources, double time);
  void log_author(std::int64_t number, const std::string& author);

  StoreLimits limits_;
  Published<Snapshot> snapshot_;
  std::shared_ptr<const Snapshot> engine_snapshot_;  // the engine's thread's last one

  // Submissions the engine has not read yet, as the engine's author_of sees them: put
  // by the submitting thread (one at a time), read by the engine's thread alone, so the
  // mailbox's read lock is the engine's own.
  struct PendingAuthor {
    std::int64_t number = 0;
    std::string author;
    std::shared_ptr<const std::string> text;
  };
  std::mutex submit_mutex_;  // one submission at a time (held across its write and fsync)
  std::vector<PendingAuthor> pending_;  // the submitters' copy (submit_mutex_)
  Published<std::vector<PendingAuthor>> pending_authors_;
  std::atomic<std::int64_t> engine_next_rpl_{1};  // the engine has read every number below
  std::map<std::int64_t, std::string> logged_authors_;  // from earlier runs; set before the run

  // What the engine read of each patch, pushed on its thread, taken by request threads.
  struct Outcome {
    std::int64_t number = 0;
    std::string author;
    bool applied = false;
    std::string diagnostics;
    std::int64_t cycle = 0;
    double time = 0;
  };
  mutable Inbox<Outcome> outcomes_;
  mutable std::mutex ledger_mutex_;  // the ledger below; request threads and submitters only
  mutable std::map<std::int64_t, PatchEntry> patches_;
  std::string authors_path_;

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
