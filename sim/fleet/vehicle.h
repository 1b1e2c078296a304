#pragma once
// One simulated UAV: kinematics (kinematics.h), the task it is executing and the rest
// of the plan the CCS gave it, and its Resource_State record.
//
// The CCS owns allocation: it calls assign_plan with the vehicle's ordered tasks. The
// first task of the plan is the one flown; when a travel task is done the vehicle
// reports it and starts the next. A track task is flown until a new plan drops it.
// With nothing to do the vehicle holds a circle of its turn radius (a fixed wing
// cannot stop).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ir/state_documents.h"
#include "sim/fleet/kinematics.h"
#include "sim/fleet/task_executor.h"
#include "sim/geometry/local_frame.h"
#include "sim/geometry/task_geometry.h"

namespace csl::sim {

struct PlannedTask {
  std::string id;
  TaskGeometry geometry;
};

enum class VehicleEventKind { TaskStarted, TaskDone };

struct VehicleEvent {
  VehicleEventKind kind = VehicleEventKind::TaskStarted;
  std::string vehicle_id;
  std::string task_id;
  double time = 0;  // seconds since the run started
};

struct TrackPoint {
  double time = 0;
  Vec2 position = Vec2::Zero();
};

class Vehicle {
 public:
  Vehicle(std::string id, const Pose& pose, VehicleParams params = {}, double time = 0,
          ExecutorOptions options = {});

  [[nodiscard]] const std::string& id() const { return id_; }
  [[nodiscard]] const Pose& pose() const { return pose_; }
  [[nodiscard]] const VehicleParams& params() const { return params_; }
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] double turn_rate() const { return turn_rate_; }    // last command, rad/s
  [[nodiscard]] double battery_level() const { return battery_; }  // percent
  [[nodiscard]] const std::vector<TrackPoint>& track() const { return track_; }

  // Replaces the plan. If the task being flown is still first it goes on undisturbed;
  // otherwise it is dropped (no event: the CCS decided) and the new first task starts
  // at the next step. An empty plan makes the vehicle idle.
  void assign_plan(std::vector<PlannedTask> plan);
  // The task being flown (started), if any.
  [[nodiscard]] std::optional<std::string> current_task() const;
  // The plan's task ids in order, the current one first.
  [[nodiscard]] std::vector<std::string> plan_ids() const;
  // A mission update: the task's geometry changes; if it is being flown, its path is
  // re-planned from the current pose, without reassignment. False if the task is not
  // in this vehicle's plan.
  bool replace_geometry(std::string_view task_id, TaskGeometry geometry);

  // Flies `dt` seconds in integration steps of at most kIntegrationStep, appending the
  // task started/done events, in order, to `events`.
  void step(double dt, std::vector<VehicleEvent>& events);

  // The paper's RESOURCE record: position in lat/lon through `frame`, yaw in degrees
  // clockwise from north, roll from the turn rate (coordinated turn), battery.
  [[nodiscard]] ir::ResourceRecord resource_record(const LocalFrame& frame) const;

 private:
  void integrate(double dt, std::vector<VehicleEvent>& events);
  void start_next(std::vector<VehicleEvent>& events);

  std::string id_;
  Pose pose_;
  VehicleParams params_;
  ExecutorOptions options_;
  double time_ = 0;
  double turn_rate_ = 0;
  double battery_ = 100;
  double status_time_ = 0;
  double next_track_sample_ = 0;
  std::vector<PlannedTask> plan_;          // plan_[0] is the current task when executor_ is set
  std::optional<TaskExecutor> executor_;  // the started task
  std::vector<TrackPoint> track_;
};

}  // namespace csl::sim
