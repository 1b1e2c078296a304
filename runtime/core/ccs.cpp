// Applying a CCS report: legal status moves only (CSL-SEMANTICS.md section 3).
#include "runtime/core/ccs.h"

#include "runtime/core/state_editor.h"

namespace csl::runtime {
namespace {

using ir::TaskStatus;

void move(StateEditor& editor, TaskId id, TaskStatus to, double now, CcsApplyResult& out) {
  const TaskEntry& task = editor.state().task(id);
  StatusChange change{id, task.id, task.status, to, now, task.agent};
  editor.set_status(id, to, now);
  editor.mark_changed(id);
  change.agent = editor.state().task(id).agent;
  out.changes.push_back(std::move(change));
}

}  // namespace

CcsApplyResult apply_ccs_report(CslState& state, const CcsReport& report, double now) {
  CcsApplyResult out;
  StateEditor editor(state, nullptr);
  for (const ir::TaskRecord& record : report.task_updates) {
    TaskId id = state.find_task(record.id);
    if (!id.valid()) {
      out.ignored.push_back(IgnoredUpdate{record.id, "unknown task"});
      continue;
    }
    const TaskEntry& task = state.task(id);
    TaskStatus from = task.status;
    TaskStatus to = record.status;
    if (ir::is_terminal(from)) {
      if (to != from) out.ignored.push_back(IgnoredUpdate{record.id, "task is " + std::string(ir::to_string(from))});
      continue;
    }
    if (to == TaskStatus::Cancelled) {
      out.ignored.push_back(IgnoredUpdate{record.id, "the CCS cannot cancel a task; only RPL does"});
      continue;
    }
    // Legal: todo->assigned, assigned->done, assigned->todo, todo->done (via assigned),
    // and same-status updates of agent/step/cost.
    bool legal = from == to || (from == TaskStatus::Todo && to == TaskStatus::Assigned) ||
                 (from == TaskStatus::Assigned && to == TaskStatus::Done) ||
                 (from == TaskStatus::Assigned && to == TaskStatus::Todo) ||
                 (from == TaskStatus::Todo && to == TaskStatus::Done);
    if (!legal) {
      out.ignored.push_back(IgnoredUpdate{record.id, "illegal move " + std::string(ir::to_string(from)) +
                                                         " -> " + std::string(ir::to_string(to))});
      continue;
    }
    if (to == TaskStatus::Todo) {
      // Back to the pool: the change names the agent that left, then the task has none.
      if (from != to) move(editor, id, to, now, out);
      editor.set_assignment(id, std::string(), -1, 0);
      continue;
    }
    if (task.agent != record.agent_id || task.step != record.step || task.cost != record.cost) {
      editor.set_assignment(id, record.agent_id, record.step, record.cost);
    }
    if (from == to) continue;
    if (from == TaskStatus::Todo && to == TaskStatus::Done) move(editor, id, TaskStatus::Assigned, now, out);
    move(editor, id, to, now, out);
  }
  if (report.resources) editor.set_resources(*report.resources);
  return out;
}

}  // namespace csl::runtime
