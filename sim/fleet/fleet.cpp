#include "sim/fleet/fleet.h"

#include <algorithm>

namespace csl::sim {

Fleet::Fleet(LocalFrame frame, double start_time) : frame_(std::move(frame)), time_(start_time) {}

Vehicle* Fleet::join(std::string id, const Pose& pose, VehicleParams params, ExecutorOptions options) {
  if (find(id) != nullptr) return nullptr;
  vehicles_.emplace_back(std::move(id), pose, params, time_, options);
  return &vehicles_.back();
}

Vehicle* Fleet::join_at(std::string id, const GeoPosition& where, double yaw_degrees,
                        VehicleParams params, ExecutorOptions options) {
  const Pose pose{frame_.to_local(where.lat, where.lon), heading_from_yaw_degrees(yaw_degrees)};
  return join(std::move(id), pose, params, options);
}

bool Fleet::leave(std::string_view id) {
  const auto it = std::find_if(vehicles_.begin(), vehicles_.end(),
                               [&](const Vehicle& v) { return v.id() == id; });
  if (it == vehicles_.end()) return false;
  vehicles_.erase(it);
  return true;
}

Vehicle* Fleet::find(std::string_view id) {
  for (Vehicle& v : vehicles_) {
    if (v.id() == id) return &v;
  }
  return nullptr;
}

const Vehicle* Fleet::find(std::string_view id) const {
  for (const Vehicle& v : vehicles_) {
    if (v.id() == id) return &v;
  }
  return nullptr;
}

std::vector<VehicleEvent> Fleet::step(double dt) {
  std::vector<VehicleEvent> events;
  if (!(dt > 0)) return events;
  for (Vehicle& v : vehicles_) v.step(dt, events);
  time_ += dt;
  std::stable_sort(events.begin(), events.end(),
                   [](const VehicleEvent& a, const VehicleEvent& b) { return a.time < b.time; });
  return events;
}

ir::ResourceState Fleet::resource_state(std::string agent_id) const {
  ir::ResourceState state;
  state.agent_id = std::move(agent_id);
  state.send_time = time_;
  state.resources.reserve(vehicles_.size());
  for (const Vehicle& v : vehicles_) state.resources.push_back(v.resource_record(frame_));
  return state;
}

}  // namespace csl::sim
