#pragma once
// The simulated fleet: the vehicles in one local frame and one clock. Vehicles join
// and leave at any time; step(dt) flies them all and gathers their events.
#include <string>
#include <string_view>
#include <vector>

#include "ir/state_documents.h"
#include "sim/fleet/vehicle.h"
#include "sim/geometry/local_frame.h"

namespace csl::sim {

class Fleet {
 public:
  explicit Fleet(LocalFrame frame, double start_time = 0);

  [[nodiscard]] const LocalFrame& frame() const { return frame_; }
  [[nodiscard]] double time() const { return time_; }

  // Adds a vehicle at the fleet's current time; nullptr if the id is taken. Pointers
  // returned by join and find stay valid until the next join or leave.
  Vehicle* join(std::string id, const Pose& pose, VehicleParams params = {},
                ExecutorOptions options = {});
  // The same at a geographic position and an aviation yaw (degrees from north).
  Vehicle* join_at(std::string id, const GeoPosition& where, double yaw_degrees,
                   VehicleParams params = {}, ExecutorOptions options = {});
  // Removes a vehicle (it leaves or fails); false if there is none with that id.
  bool leave(std::string_view id);

  [[nodiscard]] Vehicle* find(std::string_view id);
  [[nodiscard]] const Vehicle* find(std::string_view id) const;
  [[nodiscard]] std::vector<Vehicle>& vehicles() { return vehicles_; }
  [[nodiscard]] const std::vector<Vehicle>& vehicles() const { return vehicles_; }

  // Flies every vehicle `dt` seconds; the events of all, in time order.
  std::vector<VehicleEvent> step(double dt);

  // Every vehicle's RESOURCE record, sent as `agent_id` at the current time.
  [[nodiscard]] ir::ResourceState resource_state(std::string agent_id = "fleet") const;

 private:
  LocalFrame frame_;
  double time_ = 0;
  std::vector<Vehicle> vehicles_;
};

}  // namespace csl::sim
