// Applying a CCS report: legal status moves only (docs/SEMANTICS.md section 3).
#include "runtime/core/ccs.h"

#include <cmath>
#include <string>

#include "ir/state_vocabulary.h"
#include "runtime/core/state_editor.h"
#include "support/numbers.h"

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
    if (!(record.cost >= 0 && std::isfinite(record.cost)) || record.step < ir::kNoStep) {
      out.ignored.push_back(IgnoredUpdate{
          record.id, "step " + std::to_string(record.step) + " and cost " +
                         format_number(record.cost) + " are not a plan position and metres"});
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
      editor.set_assignment(id, std::string(), ir::kNoStep, 0);
      continue;
    }
    if (task.agent != record.agent_id || task.step != record.step || task.cost != record.cost) {
      editor.set_assignment(id, record.agent_id, record.step, record.cost);
    }
    if (from == to) continue;
    if (from == TaskStatus::Todo && to == TaskStatus::Done) move(editor, id, TaskStatus::Assigned, now, out);
    move(editor, id, to, now, out);
  }
  if (report.resources) {
    // Only records whose numbers are in range (ir/state_vocabulary.h): no NaN position
    // enters the state, or its journal.
    ir::ResourceState resources = *report.resources;
    std::erase_if(resources.resources, [&](const ir::ResourceRecord& r) {
      std::optional<std::string> problem = ir::resource_problem(r);
      if (problem) out.ignored.push_back(IgnoredUpdate{r.agent_id, std::move(*problem)});
      return problem.has_value();
    });
    editor.set_resources(std::move(resources));
  }
  return out;
}

}  // namespace csl::runtime
