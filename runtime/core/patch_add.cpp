// ADD_ACTION (docs/SEMANTICS.md section 5).
#include "ir/checker_messages.h"
#include "runtime/core/firing.h"
#include "runtime/core/patch_commands.h"

namespace csl::runtime {
namespace {

std::vector<std::string> composite_ids(const ir::Net& net) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < net.mission_count(); ++i) {
    const ir::MissionNode& m = net.mission(MissionId(static_cast<std::int32_t>(i)));
    if (m.alive && !m.is_primitive()) out.push_back(m.id);
  }
  return out;
}

// The composite mission named by `parent`, or none for the top level; false on error.
bool resolve_parent(CommandContext& ctx, const std::optional<ast::Ref>& parent, MissionId& out) {
  out = MissionId::none();
  if (!parent) return true;
  const ir::Net& net = ctx.editor.net();
  Location at = parent->location.known() ? parent->location : Location{};
  auto ref = net.find(parent->text);
  if (!ref) {
    ctx.diagnostics.error(at, "unknown parent mission '" + parent->text + "'" +
                                  ir::known_ids_hint("composite missions", parent->text, composite_ids(net)));
    return false;
  }
  if (ref->kind != ir::ElementKind::Mission) {
    ctx.diagnostics.error(at, "parent '" + parent->text + "' is a " +
                                  std::string(ir::to_string(ref->kind)) + ", not a composite mission");
    return false;
  }
  if (net.mission(ref->mission()).is_primitive()) {
    ctx.diagnostics.error(at, "parent '" + parent->text + "' is a primitive mission; elements are "
                                                          "added into composite missions" +
                                  ir::known_ids_hint("composite missions", parent->text, composite_ids(net)));
    return false;
  }
  out = ref->mission();
  return true;
}

// The live primitive mission a TOKEN/TASK names; none on error (reported).
MissionId task_mission(CommandContext& ctx, const ast::Ref& mid, const std::string& what) {
  const ir::Net& net = ctx.editor.net();
  auto ref = net.find(mid.text);
  if (!ref || ref->kind != ir::ElementKind::Mission) {
    std::string is = ref ? "; '" + mid.text + "' is a " + std::string(ir::to_string(ref->kind)) : "";
    ctx.diagnostics.error(mid.location, "unknown mission '" + mid.text + "' in " + what + is +
                                            mission_hint(net, mid.text, true));
    return MissionId::none();
  }
  if (!net.mission(ref->mission()).is_primitive()) {
    ctx.diagnostics.error(mid.location, what + " is in composite mission '" + mid.text +
                                            "'; a composite mission is a scope and holds no tasks" +
                                            mission_hint(net, mid.text, true));
    return MissionId::none();
  }
  return ref->mission();
}

bool add_token(CommandContext& ctx, const ast::Token& token) {
  std::string what = "TOKEN '" + token.task.text + "'";
  MissionId mission = task_mission(ctx, token.mission, what);
  if (!mission.valid()) return false;
  const CslState& state = ctx.editor.state();
  TaskId existing = state.find_task(token.task.text);
  if (!existing.valid()) {
    TaskId t = ctx.editor.create_task(token.task.text, mission, ctx.now, true, token.location,
                                      placement(ctx.editor.state(), mission));
    ctx.effect(PatchEffect::Kind::CreatedTask, state.task(t).id, token.mission.text);
    return true;
  }
  const TaskEntry& task = state.task(existing);
  if (task.mission != mission) {
    ctx.diagnostics.error(token.task.location,
                          "task '" + task.id + "' belongs to mission '" + task.mission_id +
                              "', not '" + token.mission.text + "'; a TOKEN on an existing task names its mission");
    return false;
  }
  if (task.token) {
    ctx.diagnostics.error(token.task.location, "task '" + task.id + "' of mission '" + task.mission_id +
                                                   "' already holds a token; a task has at most one");
    return false;
  }
  ctx.editor.set_token(existing, true);
  ctx.effect(PatchEffect::Kind::AddedToken, task.id, task.mission_id);
  return true;
}

bool add_task(CommandContext& ctx, const ast::Task& task) {
  std::string what = "TASK '" + task.task.text + "'";
  MissionId mission = task_mission(ctx, task.mission, what);
  if (!mission.valid()) return false;
  const CslState& state = ctx.editor.state();
  TaskId existing = state.find_task(task.task.text);
  if (existing.valid()) {
    const TaskEntry& old = state.task(existing);
    ctx.diagnostics.error(task.task.location, "task id '" + task.task.text + "' is already used by a task of mission '" +
                                                  old.mission_id + "'; task ids are never reused");
    return false;
  }
  TaskId t = ctx.editor.create_task(task.task.text, mission, ctx.now, false, task.location,
                                    placement(ctx.editor.state(), mission));
  ctx.effect(PatchEffect::Kind::CreatedTask, state.task(t).id, task.mission.text);
  return true;
}

}  // namespace

std::string mission_hint(const ir::Net& net, const std::string& wrong, bool primitive) {
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < net.mission_count(); ++i) {
    const ir::MissionNode& m = net.mission(MissionId(static_cast<std::int32_t>(i)));
    if (m.alive && m.is_primitive() == primitive) ids.push_back(m.id);
  }
  return ir::known_ids_hint(primitive ? "primitive missions" : "composite missions", wrong, ids);
}

bool apply_add(CommandContext& ctx, const ast::AddCommand& command) {
  const ast::Element& element = command.element;
  if (const auto* token = std::get_if<ast::Token>(&element.node)) return add_token(ctx, *token);
  if (const auto* task = std::get_if<ast::Task>(&element.node)) return add_task(ctx, *task);
  MissionId scope;
  if (!resolve_parent(ctx, command.parent, scope)) return false;
  const ast::Element* one = &element;
  return ctx.editor.add_elements(scope, std::span<const ast::Element* const>(&one, 1), ctx.now,
                                 ctx.diagnostics).has_value();
}

}  // namespace csl::runtime
