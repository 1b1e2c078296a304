#include "server/snapshot_store.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "ir/vocabulary.h"

namespace csl::server {
namespace {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Metres over the ground between two reports (a local flat approximation: reports are
// a cycle apart, metres to a few hundred metres).
double ground_distance(const TrackPoint& a, const TrackPoint& b) {
  constexpr double kEarthRadius = 6371008.8;  // mean radius, metres
  constexpr double kRadians = 3.14159265358979323846 / 180;
  const double north = (b.lat - a.lat) * kRadians * kEarthRadius;
  const double east =
      (b.lon - a.lon) * kRadians * kEarthRadius * std::cos((a.lat + b.lat) / 2 * kRadians);
  return std::hypot(north, east);
}

bool same_report(const ir::ResourceRecord& a, const ir::ResourceRecord& b) {
  return a.task_id == b.task_id && a.status == b.status && a.status_time == b.status_time &&
         a.lat == b.lat && a.lon == b.lon && a.alt == b.alt && a.yaw == b.yaw &&
         a.velocity == b.velocity && a.fuel_level == b.fuel_level &&
         a.battery_level == b.battery_level && a.error_message == b.error_message;
}

nlohmann::json cycle_event(const runtime::CycleView& view) {
  nlohmann::json j{{"cycle", view.cycle}, {"time", view.time}};
  const runtime::CycleRecord& r = *view.record;
  if (r.patch) {
    j["patch"] = {{"number", r.patch->number},
                  {"status", r.patch->applied ? "applied" : "rejected"},
                  {"author", r.patch->author}};
  }
  nlohmann::json firings = nlohmann::json::array();
  for (const runtime::FiringRecord& f : r.firings) firings.push_back(f.transition);
  j["firings"] = std::move(firings);
  nlohmann::json tasks = nlohmann::json::array();
  for (const runtime::TaskEventRecord& e : r.task_events) {
    tasks.push_back({{"task", e.task},
                     {"mission", e.mission},
                     {"from", e.from ? nlohmann::json(ir::to_string(*e.from)) : nlohmann::json()},
                     {"to", ir::to_string(e.to)},
                     {"agent", e.agent},
                     {"cause", e.cause}});
  }
  j["tasks"] = std::move(tasks);
  return j;
}

}  // namespace

void SnapshotStore::published(const runtime::CycleView& view) {
  auto next = std::make_shared<Snapshot>();
  next->cycle = view.cycle;
  next->time = view.time;
  next->next_rpl = view.next_rpl;
  next->cycle_timer = view.cycle_timer;
  next->cycle_cpu_timer = view.cycle_cpu_timer;
  next->documents = view.documents;  // the engine's immutable texts: shared, not copied
  if (engine_snapshot_) {
    next->state = engine_snapshot_->state;
    next->resources = engine_snapshot_->resources;
  }
  // Only what the cycle changed is copied; the rest is the previous snapshot's.
  if (view.state_changed || !next->state) {
    next->state = std::make_shared<const runtime::CslState>(view.state);
  }
  if (view.resources_changed || !next->resources) {
    next->resources = std::make_shared<const ir::ResourceState>(view.state.resources());
  }
  engine_snapshot_ = next;
  snapshot_.publish(std::move(next));
  engine_next_rpl_.store(view.next_rpl, std::memory_order_release);
  std::vector<Event> fresh;
  if (view.record != nullptr) {
    if (const auto& patch = view.record->patch) {
      outcomes_.push(Outcome{patch->number, patch->author, patch->applied, patch->diagnostics,
                             patch->cycle, patch->time});
    }
    if (view.record->patch || !view.record->firings.empty() || !view.record->task_events.empty()) {
      fresh.push_back(Event{0, "cycle", cycle_event(view).dump()});
    }
  }
  if (view.resources_changed) {
    if (auto vehicles = record_positions(view.state.resources(), view.time)) {
      fresh.push_back(std::move(*vehicles));
    }
  }
  if (!fresh.empty()) push_events(std::move(fresh));
}

void SnapshotStore::take_outcomes() const {
  for (Outcome& o : outcomes_.take()) {
    PatchEntry& entry = patches_[o.number];
    entry.number = o.number;
    if (entry.author.empty()) entry.author = std::move(o.author);
    entry.status = o.applied ? "applied" : "rejected";
    entry.diagnostics = std::move(o.diagnostics);
    entry.cycle = o.cycle;
    entry.time = o.time;
  }
}

std::optional<Event> SnapshotStore::record_positions(const ir::ResourceState& resources,
                                                     double time) {
  for (const ir::ResourceRecord& r : resources.resources) {
    Track& track = tracks_[r.agent_id];
    const bool first = track.vehicle.empty();
    track.vehicle = r.agent_id;
    // A report that changed nothing (the same record again) is no news of the vehicle:
    // its age (the page's "last report") goes on growing.
    const TrackPoint point{r.lat, r.lon, r.alt, time};
    const bool moved = first || track.points.empty() || track.points.back().lat != r.lat ||
                       track.points.back().lon != r.lon || track.points.back().alt != r.alt;
    const bool changed = moved || !last_records_.contains(r.agent_id) ||
                         !same_report(last_records_.at(r.agent_id), r);
    if (changed) track.reported = time;
    if (!first && moved && !track.points.empty()) {
      track.distance += ground_distance(track.points.back(), point);
    }
    last_records_[r.agent_id] = r;
    track.points.push_back(point);
    while (track.points.size() > limits_.track_points) track.points.pop_front();
  }
  if (resources.resources.empty()) return std::nullopt;
  // At most one vehicles event per vehicle_event_seconds: the event's JSON and the
  // tracks' copy are made only for the reports that are sent (on the engine's thread).
  const double now = steady_seconds();
  if (now - last_vehicle_event_ < limits_.vehicle_event_seconds) return std::nullopt;
  last_vehicle_event_ = now;
  nlohmann::json vehicles = nlohmann::json::array();
  for (const ir::ResourceRecord& r : resources.resources) {
    const Track& track = tracks_.at(r.agent_id);
    vehicles.push_back({{"id", r.agent_id},
                        {"lat", r.lat},
                        {"lon", r.lon},
                        {"alt", r.alt},
                        {"heading", r.yaw ? nlohmann::json(*r.yaw) : nlohmann::json()},
                        {"task", r.task_id ? nlohmann::json(*r.task_id) : nlohmann::json()},
                        {"distance", track.distance},
                        {"reported", track.reported}});
  }
  auto copy = std::make_shared<std::vector<Track>>();
  for (const auto& [id, track] : tracks_) copy->push_back(track);
  published_tracks_.publish(std::move(copy));
  return Event{0, "vehicles",
               nlohmann::json{{"time", time}, {"vehicles", std::move(vehicles)}}.dump()};
}

void SnapshotStore::push_events(std::vector<Event> fresh) {
  // The engine's thread alone publishes, so its last ring is the latest. The new ring
  // shares every event of the old one (a pointer copy each), which stays as it was for
  // the streams still reading it.
  auto next = std::make_shared<EventRing>(*engine_events_);
  for (Event& e : fresh) {
    e.id = next->next_id++;
    next->events.push_back(std::make_shared<const Event>(std::move(e)));
  }
  if (next->events.size() > limits_.events) {
    next->events.erase(next->events.begin(),
                       next->events.begin() + static_cast<std::ptrdiff_t>(next->events.size() - limits_.events));
  }
  engine_events_ = next;
  events_.publish(std::move(next));
  if (relayed_.load(std::memory_order_acquire)) {
    published_.notify_all();  // one thread to wake
  } else {
    events_changed_.notify_all();
  }
}

void SnapshotStore::relay_events(const std::atomic<bool>& stop) {
  relayed_.store(true, std::memory_order_release);
  std::uint32_t seen = published_.value();
  while (!stop.load()) {
    published_.wait(seen, std::chrono::milliseconds(200));
    const std::uint32_t now = published_.value();
    if (now != seen) {
      seen = now;
      events_changed_.notify_all();
    }
  }
  relayed_.store(false, std::memory_order_release);
  events_changed_.notify_all();  // an event the engine published as the relay stopped
}

std::string SnapshotStore::author_of(std::int64_t number, std::string_view text) const {
  if (const auto pending = pending_authors_.latest()) {
    for (const PendingAuthor& p : *pending) {
      if (p.number == number && *p.text == text) return p.author;
    }
  }
  auto logged = logged_authors_.find(number);
  return logged == logged_authors_.end() ? std::string() : logged->second;
}

void SnapshotStore::hand_over_pending() {
  // The engine has read every number below its next one: those it no longer asks about.
  const std::int64_t taken = engine_next_rpl_.load(std::memory_order_acquire);
  std::erase_if(pending_, [&](const PendingAuthor& p) { return p.number < taken; });
  pending_authors_.publish(std::make_shared<const std::vector<PendingAuthor>>(pending_));
}

std::optional<std::int64_t> SnapshotStore::submit(const std::string& author, double now,
                                                  const runtime::RplFolder& folder,
                                                  const std::string& text,
                                                  runtime::SyncMode sync, std::string& error,
                                                  std::int64_t at_least) {
  std::lock_guard submitting(submit_mutex_);
  auto shared_text = std::make_shared<const std::string>(text);
  // The engine may read N.xml as soon as it is linked: it knows N's author before. A
  // number another writer took meanwhile is given up for the next (submit() tries it).
  const auto mine = [&](const PendingAuthor& p) { return p.text == shared_text; };
  const std::optional<std::int64_t> submitted =
      folder.submit(text, sync, error, at_least, [&](std::int64_t number) {
        const auto it = std::find_if(pending_.begin(), pending_.end(), mine);
        if (it == pending_.end()) {
          pending_.push_back(PendingAuthor{number, author, shared_text});
        } else {
          it->number = number;
        }
        hand_over_pending();
      });
  if (!submitted) {
    std::erase_if(pending_, mine);
    hand_over_pending();
    return std::nullopt;
  }
  const std::int64_t number = *submitted;
  {
    std::lock_guard lock(ledger_mutex_);
    PatchEntry& entry = patches_[number];
    entry.number = number;
    entry.author = author;
    entry.submitted = now;
  }
  log_author(number, author);
  return number;
}

bool SnapshotStore::keep_authors_in(const std::string& path, std::string& error) {
  std::lock_guard submitting(submit_mutex_);  // log_author reads the path under it
  std::lock_guard lock(ledger_mutex_);
  authors_path_ = path;
  std::ifstream in(path, std::ios::binary);
  if (!in) return true;  // none yet
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::size_t start = 0, n = 0;
  while (start < text.size()) {
    ++n;
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      // A last line cut by a crash: dropped, so the next line starts on a line of its own.
      std::error_code ec;
      std::filesystem::resize_file(path, start, ec);
      if (ec) {
        error = path + ": cannot cut its unfinished last line: " + ec.message();
        return false;
      }
      break;
    }
    nlohmann::json j = nlohmann::json::parse(text.substr(start, end - start), nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j["number"].is_number_integer() ||
        !j["author"].is_string()) {
      error = path + ":" + std::to_string(n) + ": not a {\"number\", \"author\"} line";
      return false;
    }
    logged_authors_[j["number"].get<std::int64_t>()] = j["author"].get<std::string>();
    start = end + 1;
  }
  return true;
}

void SnapshotStore::log_author(std::int64_t number, const std::string& author) {
  if (authors_path_.empty()) return;
  const std::string line = nlohmann::json{{"number", number}, {"author", author}}.dump() + "\n";
  // O_APPEND: each line lands whole at the end; fsync before the 202 goes out.
  const int fd = ::open(authors_path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0600);
  if (fd < 0) return;  // the author is still journaled unless the process dies first
  const ssize_t written = ::write(fd, line.data(), line.size());
  if (written == static_cast<ssize_t>(line.size())) ::fsync(fd);
  ::close(fd);
}

std::shared_ptr<const Snapshot> SnapshotStore::latest() const { return snapshot_.latest(); }

std::vector<PatchEntry> SnapshotStore::patches() const {
  std::lock_guard lock(ledger_mutex_);
  take_outcomes();
  std::vector<PatchEntry> out;
  for (const auto& [number, entry] : patches_) out.push_back(entry);
  return out;
}

std::optional<PatchEntry> SnapshotStore::patch(std::int64_t number) const {
  std::lock_guard lock(ledger_mutex_);
  take_outcomes();
  auto it = patches_.find(number);
  if (it == patches_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::vector<Event>> SnapshotStore::events_after(std::int64_t last_id) const {
  std::shared_ptr<const EventRing> ring = events_.latest();
  if (!ring) ring = std::make_shared<const EventRing>();  // nothing published yet
  std::vector<Event> out;
  // An id this process never gave (past its last; the stream's epoch, server/event_id.h,
  // already turns away the ids of a process before a restart) is as unknown as one that
  // left the ring.
  if (last_id >= ring->next_id) return std::nullopt;
  if (last_id + 1 == ring->next_id) return out;
  const std::int64_t first = ring->next_id - static_cast<std::int64_t>(ring->events.size());
  if (ring->events.empty() || first > last_id + 1) return std::nullopt;
  for (auto i = static_cast<std::size_t>(last_id + 1 - first); i < ring->events.size(); ++i) {
    out.push_back(*ring->events[i]);
  }
  return out;
}

void SnapshotStore::wait_for_event(std::int64_t last_id, int timeout_ms) const {
  // The counter is read before the ring: an event published in between changes it, and
  // the wait returns at once.
  const std::uint32_t seen = events_changed_.value();
  if (last_event_id() > last_id) return;
  events_changed_.wait(seen, std::chrono::milliseconds(timeout_ms));
}

std::int64_t SnapshotStore::last_event_id() const {
  const std::shared_ptr<const EventRing> ring = events_.latest();
  return ring ? ring->next_id - 1 : 0;
}

std::vector<SnapshotStore::Track> SnapshotStore::tracks() const {
  const std::shared_ptr<const std::vector<Track>> tracks = published_tracks_.latest();
  return tracks ? *tracks : std::vector<Track>();
}

}  // namespace csl::server
