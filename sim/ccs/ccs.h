#pragma once
// The Collaborative Control System facade (docs/SEMANTICS.md section 7): what the fleet
// simulator and, through runtime/engine/ccs_port.h, the engine drive. It holds the
// Task_State it was published, the agents it hears from, and their plans; every step()
// re-plans with hysteresis (replan.h) from the agents' current poses.
//
// Wiring (e.g. `cslrun --sim`), once per Publisher cycle at time `now`:
//   ccs.publish(task_state);                 // CcsPort::publish: the engine's Task_State
//   for each vehicle: ccs.heartbeat(now, {id, pose, speed, turn_radius, flying});
//   for each vehicle that finished its travel task: ccs.task_done(task_id, now);
//   for each vehicle that left: ccs.leave(id);
//   ccs.step(now);                           // timeouts, re-plan
//   vehicle(id).execute(ccs.plan(id).front()) // the fleet flies the first step
//   CcsReport{ccs.take_task_updates(), fleet resource state}  // CcsPort::collect
// Task updates: assigned (agent_id, step = index in the plan, cost = that step's metres),
// back to todo (agent_id empty, step -1, cost 0) when a task loses its agent, done.
// Vehicle physics stay out: the Ccs only plans.
//
// An agent is gone when leave() is called or it has not sent a heartbeat for
//   timeout_factor * (planned completion time of its first step, seconds) + margin;
// its tasks return to todo and are re-allocated at that step().
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ir/state_documents.h"
#include "sim/ccs/cost_model.h"
#include "sim/ccs/replan.h"
#include "sim/ccs/task_updates.h"
#include "sim/geometry/local_frame.h"
#include "sim/geometry/task_geometry.h"

namespace csl::ccs {

struct AgentStatus {
  std::string id;
  sim::Pose pose;  // local frame
  double speed = 20;
  double turn_radius = 100;
  std::optional<std::string> flying;  // the task it has started (its plan's first step)
};

struct CcsOptions {
  HysteresisOptions hysteresis;
  // How the re-plan's challenger is built. Improved: the greedy, the local search, then
  // the exact search on up to 10 open tasks (best_allocate, local_search.h), run when
  // the open tasks or the agents changed since its last run; the steps in between use
  // the greedy challenger (the incumbent keeps the improved orders, re-costed), so a
  // cycle costs what the greedy costs.
  AllocatorKind allocator = AllocatorKind::Greedy;
  double timeout_factor = 1.5;
  double timeout_margin_seconds = 10;
};

// An open task (todo or assigned) as the engine published it, with its geometry in the
// local frame (computed once, by whoever converted the definition: the fleet port).
struct OpenTask {
  ir::TaskRecord record;
  sim::TaskGeometry geometry;
};
using OpenTasks = std::map<std::string, OpenTask>;

struct PlannedStep {
  std::string task;
  double cost = 0;             // metres
  double completion_time = 0;  // seconds after the step() that planned it
};

class Ccs {
 public:
  // model: nullptr = DubinsCostModel.
  explicit Ccs(sim::LocalFrame frame, std::unique_ptr<CostModel> model = nullptr,
               CcsOptions options = {});

  // The open tasks: every record of `state` with a definition and not terminal; their
  // geometry is computed here (sim::task_geometry in the Ccs's frame).
  void publish(const ir::TaskState& state);
  // The same with the geometry computed already (the fleet port's): not recomputed.
  void publish(OpenTasks tasks);
  void heartbeat(double now, const AgentStatus& status);
  void leave(const std::string& agent);
  void task_done(const std::string& task, double now);
  void step(double now);

  // The agent's plan (empty if unknown or idle).
  [[nodiscard]] const std::vector<PlannedStep>& plan(const std::string& agent) const;
  [[nodiscard]] const std::map<std::string, std::vector<PlannedStep>>& plans() const {
    return plans_;
  }
  // Records of the tasks whose status, agent, step or cost changed since the last call.
  [[nodiscard]] std::vector<ir::TaskRecord> take_task_updates();
  [[nodiscard]] bool last_step_replaced() const { return replaced_; }

 private:
  struct KnownAgent {
    AgentStatus status;
    double last_heard = 0;
  };
  void drop_agent(const std::string& agent);
  void emit(const ir::TaskRecord& desired);

  sim::LocalFrame frame_;
  std::unique_ptr<CostModel> model_;
  CcsOptions options_;
  OpenTasks tasks_;  // open tasks with a definition, as published
  std::set<std::string> done_;
  std::map<std::string, KnownAgent> agents_;
  std::map<std::string, std::vector<PlannedStep>> plans_;
  TaskUpdates updates_;
  double now_ = 0;
  bool replaced_ = false;
  std::string improved_for_;  // the open tasks and agents of the last improved challenger
};

}  // namespace csl::ccs
