// DELETE_ACTION (docs/SEMANTICS.md section 5).
#include "runtime/core/patch_commands.h"

namespace csl::runtime {
namespace {

using ir::ElementKind;

bool is_task_kind(ElementKind k) { return k == ElementKind::Token || k == ElementKind::Task; }

void record_removed(CommandContext& ctx, const ir::Removed& removed) {
  const ir::Net& net = ctx.editor.net();
  for (MissionId m : removed.missions) ctx.effect(PatchEffect::Kind::DeletedMission, net.mission(m).id);
  for (TransitionId t : removed.transitions) ctx.effect(PatchEffect::Kind::DeletedTransition, net.transition(t).id);
  for (ir::InputArcId a : removed.input_arcs) ctx.effect(PatchEffect::Kind::DeletedInputArc, net.input_arc(a).id);
  for (ir::OutputArcId a : removed.output_arcs) ctx.effect(PatchEffect::Kind::DeletedOutputArc, net.output_arc(a).id);
}

// A deleted mission's tasks: tokens removed, non-terminal tasks cancelled.
void retire_tasks(CommandContext& ctx, const ir::Removed& removed) {
  const CslState& state = ctx.editor.state();
  for (MissionId m : removed.missions) {
    for (TaskId id : state.tasks_of(m)) {
      const TaskEntry& task = state.task(id);
      if (task.token) {
        ctx.editor.set_token(id, false);
        ctx.effect(PatchEffect::Kind::RemovedToken, task.id, task.mission_id);
      }
      if (!ir::is_terminal(task.status)) cancel_task(ctx, id);
    }
  }
}

bool delete_task(CommandContext& ctx, const ast::DeleteCommand& command, ElementKind kind) {
  const CslState& state = ctx.editor.state();
  TaskId id = state.find_task(command.target.text);
  if (!id.valid()) {
    ctx.diagnostics.error(command.target.location, "there is no task '" + command.target.text + "' to delete" +
                                                       std::string(kind == ElementKind::Token ? " the token of" : ""));
    return false;
  }
  const TaskEntry& task = state.task(id);
  if (kind == ElementKind::Token) {
    if (!task.token) {
      ctx.diagnostics.error(command.target.location, "task '" + task.id + "' of mission '" + task.mission_id +
                                                         "' holds no token; nothing to delete");
      return false;
    }
    ctx.editor.set_token(id, false);
    ctx.effect(PatchEffect::Kind::RemovedToken, task.id, task.mission_id);
    return true;
  }
  if (ir::is_terminal(task.status)) {
    ctx.diagnostics.warning(command.target.location,
                            "task '" + task.id + "' is already " + std::string(ir::to_string(task.status)) +
                                "; deleting it changes nothing",
                            "delete-terminal-task");
    return true;
  }
  cancel_task(ctx, id);  // decided: its token stays
  return true;
}

}  // namespace

void cancel_task(CommandContext& ctx, TaskId id) {
  const TaskEntry& task = ctx.editor.state().task(id);
  StatusChange change{id, task.id, task.status, ir::TaskStatus::Cancelled, ctx.now, task.agent};
  if (!task.agent.empty()) ctx.effect(PatchEffect::Kind::ReleasedAgent, task.id, task.agent);
  ctx.editor.set_status(id, ir::TaskStatus::Cancelled, ctx.now);
  ctx.editor.set_assignment(id, std::string(), -1, 0);
  ctx.editor.mark_changed(id);
  ctx.effect(PatchEffect::Kind::CancelledTask, change.task_id, ctx.editor.state().task(id).mission_id);
  ctx.result.status_changes.push_back(std::move(change));
}

bool apply_delete(CommandContext& ctx, const ast::DeleteCommand& command) {
  const ir::Net& net = ctx.editor.net();
  const std::string& id = command.target.text;
  std::optional<ir::ElementRef> element = net.find(id);
  bool is_task = ctx.editor.state().find_task(id).valid();
  ElementKind kind;
  if (command.kind) {
    kind = *command.kind;
  } else if (element && is_task) {
    ctx.diagnostics.error(command.target.location,
                          "id '" + id + "' names both a " + std::string(ir::to_string(element->kind)) +
                              " and a task; say which with kind=\"" +
                              std::string(ir::to_string(element->kind)) + "\" or kind=\"TASK\"");
    return false;
  } else if (element) {
    kind = element->kind;
  } else if (is_task) {
    kind = ElementKind::Task;  // decided: a bare task id cancels the task
  } else {
    ctx.diagnostics.error(command.target.location, "nothing has id '" + id + "': no element or task to delete");
    return false;
  }
  if (is_task_kind(kind)) return delete_task(ctx, command, kind);
  if (!element) {
    ctx.diagnostics.error(command.target.location, "there is no " + std::string(ir::to_string(kind)) +
                                                       " '" + id + "' to delete");
    return false;
  }
  if (element->kind != kind) {
    ctx.diagnostics.error(command.target.location, "'" + id + "' is a " + std::string(ir::to_string(element->kind)) +
                                                       ", not a " + std::string(ir::to_string(kind)));
    return false;
  }
  ir::Removed removed = ctx.editor.remove(*element);
  record_removed(ctx, removed);
  retire_tasks(ctx, removed);
  return true;
}

}  // namespace csl::runtime
