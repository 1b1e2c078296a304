#include "runtime/engine/core_records.h"

namespace csl::runtime {

FiringRecord firing_record(const Firing& firing) {
  FiringRecord r;
  r.transition = firing.transition_id;
  for (const RemovedToken& t : firing.removed) r.removed.push_back({t.task_id, t.mission_id, std::nullopt});
  for (const CreatedTask& t : firing.created) r.created.push_back({t.task_id, t.mission_id, t.placed_at});
  return r;
}

TaskEventRecord created_task_event(std::string task, std::string mission, double time,
                                   std::string cause) {
  TaskEventRecord e;
  e.task = std::move(task);
  e.mission = std::move(mission);
  e.to = ir::TaskStatus::Todo;
  e.cause = std::move(cause);
  e.time = time;
  return e;
}

TaskEventRecord status_change_event(const CslState& state, const StatusChange& change,
                                    std::string cause) {
  TaskEventRecord e;
  e.task = change.task_id;
  e.mission = state.task(change.task).mission_id;
  e.from = change.from;
  e.to = change.to;
  e.agent = change.agent;
  e.cause = std::move(cause);
  e.time = change.time;
  return e;
}

void append_firing_events(const Firing& firing, double now, std::vector<TaskEventRecord>& out) {
  for (const CreatedTask& t : firing.created) {
    out.push_back(created_task_event(t.task_id, t.mission_id, now, "firing"));
  }
}

void append_ccs_events(const CslState& state, const CcsApplyResult& result,
                       std::vector<TaskEventRecord>& out) {
  for (const StatusChange& change : result.changes) {
    out.push_back(status_change_event(state, change, "ccs"));
  }
}

std::vector<TaskEventRecord> initial_task_events(const CslState& state) {
  std::vector<TaskEventRecord> events;
  for (std::size_t i = 0; i < state.task_count(); ++i) {
    const TaskEntry& task = state.task(TaskId(static_cast<std::int32_t>(i)));
    TaskEventRecord e;
    e.task = task.id;
    e.mission = task.mission_id;
    e.to = task.status;
    e.cause = "initial";
    e.time = task.creation_time;
    events.push_back(std::move(e));
  }
  return events;
}

}  // namespace csl::runtime
