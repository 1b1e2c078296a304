#include "server/state_json.h"

#include <nlohmann/json.hpp>

#include "ir/net.h"
#include "runtime/core/export.h"

namespace csl::server {
namespace {

using nlohmann::json;

json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(); }

json tasks_json(const runtime::CslState& state, double now) {
  json out = json::array();
  for (const ir::TaskRecord& t : runtime::task_state(state, now).tasks) {
    out.push_back({{"id", t.id},
                   {"mission", t.mission},
                   {"status", ir::to_string(t.status)},
                   {"agent", t.agent_id},
                   {"created", t.creation_time},
                   {"status_time", t.status_time},
                   {"step", t.step},
                   {"cost", t.cost}});
  }
  return out;
}

json resources_json(const ir::ResourceState& resources) {
  json out = json::array();
  for (const ir::ResourceRecord& r : resources.resources) {
    out.push_back({{"id", r.agent_id},
                   {"task", r.task_id ? json(*r.task_id) : json()},
                   {"status", r.status == ir::ResourceStatus::Idle ? "idle" : "assigned"},
                   {"status_time", r.status_time},
                   {"lat", r.lat},
                   {"lon", r.lon},
                   {"alt", r.alt},
                   {"heading", optional_number(r.yaw)},
                   {"velocity", optional_number(r.velocity)},
                   {"fuel_level", optional_number(r.fuel_level)},
                   {"battery_level", optional_number(r.battery_level)},
                   {"error", r.error_message ? json(*r.error_message) : json()}});
  }
  return out;
}

json tokens_json(const runtime::CslState& state) {
  json out = json::array();
  for (const ir::TokenRecord& t : runtime::token_state(state).tokens) {
    out.push_back({{"mission", t.mission}, {"task", t.task}});
  }
  return out;
}

// A primitive's points as [lat, lon, alt] (alt null when not written), for the page's map.
json points_json(const ir::MissionNode& m) {
  json points = json::array();
  if (!m.primitive) return points;
  for (const ast::Point& p : m.primitive->points) {
    points.push_back({p.lat, p.lon, p.alt ? json(*p.alt) : json()});
  }
  return points;
}

json controller_json(const ir::Net& net) {
  json missions = json::array();
  for (std::size_t i = 0; i < net.mission_count(); ++i) {
    const ir::MissionNode& m = net.mission(ir::MissionId(static_cast<std::int32_t>(i)));
    if (!m.alive) continue;
    missions.push_back({{"id", m.id},
                        {"name", m.name ? json(*m.name) : json()},
                        {"parent", m.parent.valid() ? json(net.mission(m.parent).id) : json()},
                        {"primitive", m.primitive ? json(ir::to_string(m.primitive->kind()))
                                                  : json()},
                        {"points", points_json(m)}});
  }
  json transitions = json::array();
  for (std::size_t i = 0; i < net.transition_count(); ++i) {
    const ir::TransitionNode& t = net.transition(ir::TransitionId(static_cast<std::int32_t>(i)));
    if (!t.alive) continue;
    transitions.push_back({{"id", t.id},
                           {"scope", t.scope.valid() ? json(net.mission(t.scope).id) : json()},
                           {"last_fired", optional_number(t.last_fired)}});
  }
  return {{"missions", std::move(missions)}, {"transitions", std::move(transitions)}};
}

}  // namespace

std::string state_json(const Snapshot& snapshot) {
  const runtime::CslState& state = *snapshot.state;
  json j{{"time", snapshot.time},
         {"cycle", snapshot.cycle},
         {"next_rpl", snapshot.next_rpl},
         {"tasks", tasks_json(state, snapshot.time)},
         {"resources", resources_json(*snapshot.resources)},
         {"tokens", tokens_json(state)},
         {"controller", controller_json(state.net())}};
  return j.dump();
}

std::string me_json(const User& user) {
  return json{{"name", user.name}, {"role", to_string(user.role)}, {"scope", user.scope}}.dump();
}

std::string tracks_json(const std::vector<SnapshotStore::Track>& tracks) {
  json out = json::array();
  for (const SnapshotStore::Track& t : tracks) {
    json points = json::array();
    for (const TrackPoint& p : t.points) points.push_back({p.time, p.lat, p.lon, p.alt});
    out.push_back({{"vehicle", t.vehicle},
                   {"distance", t.distance},
                   {"reported", t.reported},
                   {"points", std::move(points)}});
  }
  return json{{"tracks", std::move(out)}}.dump();
}

std::string error_json(const std::string& message, const Diagnostics* diagnostics,
                       SourceId patch) {
  json list = json::array();
  // A line and column of the submitted text, or 0 and 0.
  const auto place = [patch](const Location& l) {
    const bool in_patch = !patch.valid() || l.file == patch;
    return std::pair{in_patch ? l.line : 0U, in_patch ? l.column : 0U};
  };
  if (diagnostics != nullptr) {
    for (const Diagnostic& d : diagnostics->sorted()) {
      json notes = json::array();
      for (const DiagnosticNote& n : d.notes) {
        const auto [line, column] = place(n.location);
        notes.push_back({{"line", line}, {"column", column}, {"message", n.message}});
      }
      const auto [line, column] = place(d.location);
      list.push_back({{"line", line},
                      {"column", column},
                      {"severity", severity_name(d.severity)},
                      {"message", d.message},
                      {"code", d.code},
                      {"notes", std::move(notes)}});
    }
  }
  return json{{"error", message}, {"diagnostics", std::move(list)}}.dump();
}

std::string patch_json(const PatchEntry& e) {
  return json{{"number", e.number},
              {"author", e.author},
              {"submitted", e.submitted},
              {"status", e.status},
              {"diagnostics", e.diagnostics},
              {"cycle", e.cycle ? json(*e.cycle) : json()},
              {"time", e.time ? json(*e.time) : json()}}
      .dump();
}

std::string patches_json(const std::vector<PatchEntry>& entries) {
  json out = json::array();
  for (const PatchEntry& e : entries) out.push_back(json::parse(patch_json(e)));
  return json{{"patches", std::move(out)}}.dump();
}

}  // namespace csl::server
