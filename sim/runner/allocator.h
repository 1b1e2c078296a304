#pragma once
// The CCS as the simulated fleet drives it, centralised or distributed (docs/SIMULATOR.md).
// Once per engine cycle the fleet port hands it the open tasks, one heartbeat per vehicle
// still answering and the tasks the vehicles finished, calls step(now), then reads each
// vehicle's plan and the task updates for the engine. A vehicle that leaves simply stops
// sending heartbeats: the allocator finds out by its timeout, as with a failed vehicle.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ir/state_documents.h"
#include "sim/ccs/ccs.h"
#include "sim/ccs/network.h"
#include "sim/ccs/protocol_agent.h"
#include "sim/geometry/local_frame.h"
#include "sim/geometry/task_geometry.h"

namespace csl::sim_runner {

struct VehicleStatus {
  std::string id;
  sim::Pose pose;
  double speed = 20;
  double turn_radius = 100;
  std::optional<std::string> flying;  // the task it has started
  // The started task's predicted end pose and remaining time (bids go on from there);
  // closed: it is a track task, which never ends.
  sim::Pose flying_end;
  double flying_seconds = 0;
  bool flying_closed = false;
};

// An open task (todo or assigned) as the engine published it, with its geometry: the
// fleet port converts each definition once and every allocator takes it from there.
using OpenTask = ccs::OpenTask;
using OpenTasks = ccs::OpenTasks;

class Allocator {
 public:
  virtual ~Allocator() = default;
  // The open tasks changed (the port keeps the whole Task_State and passes it here).
  virtual void set_tasks(const OpenTasks& open) = 0;
  virtual void heartbeat(double now, const VehicleStatus& status) = 0;
  virtual void task_done(const std::string& task, double now) = 0;
  virtual void step(double now) = 0;
  // The vehicle's ordered plan (task ids; the first is flown).
  [[nodiscard]] virtual std::vector<std::string> plan(const std::string& vehicle) const = 0;
  // Records of the tasks whose status, agent, step or cost changed since the last call.
  [[nodiscard]] virtual std::vector<ir::TaskRecord> take_task_updates() = 0;
  // One line on what it did (for the summary).
  [[nodiscard]] virtual std::string describe() const = 0;
};

// The Ccs facade (sim/ccs/ccs.h): one central multi-step greedy with hysteresis.
// options.allocator: the greedy (the paper's) or the improved one (sim/ccs/local_search.h).
std::unique_ptr<Allocator> make_centralised_allocator(const sim::LocalFrame& frame,
                                                      ccs::CcsOptions options = {});

struct DistributedOptions {
  ccs::ProtocolOptions protocol;
  ccs::NetworkOptions network;
  int rounds_per_step = 1;  // protocol rounds per engine cycle
};
// One ProtocolAgent per vehicle over a SimNetwork (sim/ccs/protocol_agent.h, network.h).
std::unique_ptr<Allocator> make_distributed_allocator(DistributedOptions options);

}  // namespace csl::sim_runner
