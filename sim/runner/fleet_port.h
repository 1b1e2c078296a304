#pragma once
// The simulated fleet as the engine's CCS port (runtime/engine/ccs_port.h). Each engine
// cycle at time t:
//   publish(changed)  the changed Task_State: open tasks (with their definitions) go to
//                     the allocator; a changed definition (a mission update) re-plans the
//                     vehicle flying or holding that task, without reassignment;
//   collect()         scripted fleet events due by t; the fleet flies from its time to t
//                     (fixed 0.1 s integration steps inside); heartbeats and completions
//                     go to the allocator, which steps; each vehicle gets its plan (the
//                     first step is flown); returns the task updates and, at most once per
//                     resource_period (and whenever a vehicle's task changes), the
//                     fleet's Resource_State.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/engine/ccs_port.h"
#include "sim/ccs/task_updates.h"
#include "sim/fleet/fleet.h"
#include "sim/fleet/kml.h"
#include "sim/runner/allocator.h"
#include "sim/runner/sim_inputs.h"

namespace csl::sim_runner {

struct FleetPortOptions {
  std::vector<VehicleSpec> vehicles;  // at time 0
  std::vector<FleetEvent> events;     // joins and leaves
  double resource_period = 1.0;  // seconds between Resource_State reports
};

// What each vehicle did, for the summary.
struct VehicleLog {
  double joined = 0;
  std::optional<double> left;
  double distance = 0;  // metres flown
  std::vector<std::string> tasks_done;
};

struct Completion {
  std::string vehicle;
  std::string task;
  double time = 0;
};

class FleetPort final : public runtime::CcsPort {
 public:
  FleetPort(sim::LocalFrame frame, std::unique_ptr<Allocator> allocator, FleetPortOptions options);

  void publish(const ir::TaskState& changed) override;
  runtime::CcsReport collect() override;
  // The fleet and its allocator are deterministic: a restart replays the journaled run
  // through the port (runtime/engine/recovery.h), which brings the vehicles, their plans
  // and the allocator to where the interrupted run left them.
  [[nodiscard]] bool resumes_by_replay() const override { return true; }
  // Called at the end of every collect() with the fleet as it has flown (the targets'
  // sensor looks then, also while a restart replays the run).
  void on_flown(std::function<void(const sim::Fleet&)> look) { on_flown_ = std::move(look); }

  [[nodiscard]] const sim::Fleet& fleet() const { return fleet_; }
  [[nodiscard]] const Allocator& allocator() const { return *allocator_; }
  [[nodiscard]] const std::map<std::string, VehicleLog>& vehicle_logs() const { return logs_; }
  [[nodiscard]] const std::vector<Completion>& completions() const { return completions_; }
  // Fleet events still to come (timed patches are the engine's: runtime/engine/timed_patches.h).
  [[nodiscard]] bool pending() const;
  // A failure the run should stop on; empty if none.
  [[nodiscard]] const std::string& error() const { return error_; }
  // Tracks of every vehicle that flew, including those that left.
  [[nodiscard]] std::vector<sim::KmlTrack> tracks() const;

 private:
  struct Started {  // the task a vehicle is flying, as estimated when it started
    std::string task;
    double start = 0;
    double seconds = 0;
    sim::Pose end;
    bool closed = false;
  };
  void apply_fleet_events(double now);
  void join(const VehicleSpec& spec);
  void fly(double now);
  VehicleStatus status_of(const sim::Vehicle& vehicle, double now);
  void assign_plans();

  sim::Fleet fleet_;
  std::unique_ptr<Allocator> allocator_;
  FleetPortOptions options_;
  std::size_t next_event_ = 0;
  OpenTasks open_;
  ccs::ForwardedUpdates forwarded_;
  std::map<std::string, Started> started_;           // by vehicle
  std::map<std::string, VehicleLog> logs_;
  std::vector<sim::KmlTrack> departed_tracks_;
  std::vector<Completion> completions_;
  double now_ = 0;
  double next_resources_ = 0;
  bool tasks_changed_ = false;
  bool vehicle_task_changed_ = false;
  std::string error_;
  std::function<void(const sim::Fleet&)> on_flown_;
};

}  // namespace csl::sim_runner
