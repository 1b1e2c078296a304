#include "runtime/engine/core_records.h"

namespace csl::runtime {

FiringRecord firing_record(const Firing& firing) {
  FiringRecord r;
  r.transition = firing.transition_id;
  for (const RemovedToken& t : firing.removed) r.removed.push_back({t.task_id, t.mission_id});
  for (const CreatedTask& t : firing.created) r.created.push_back({t.task_id, t.mission_id});
  return r;
}

void append_firing_events(const Firing& firing, double now, std::vector<TaskEventRecord>& out) {
  for (const CreatedTask& t : firing.created) {
    TaskEventRecord e;
    e.task = t.task_id;
    e.mission = t.mission_id;
    e.to = ir::TaskStatus::Todo;
    e.cause = "firing";
    e.time = now;
    out.push_back(std::move(e));
  }
}

void append_ccs_events(const CslState& state, const CcsApplyResult& result,
                       std::vector<TaskEventRecord>& out) {
  for (const StatusChange& change : result.changes) {
    TaskEventRecord e;
    e.task = change.task_id;
    e.mission = state.task(change.task).mission_id;
    e.from = change.from;
    e.to = change.to;
    e.agent = change.agent;
    e.cause = "ccs";
    e.time = change.time;
    out.push_back(std::move(e));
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
