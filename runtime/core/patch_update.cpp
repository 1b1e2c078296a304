// UPDATE_ACTION (docs/SEMANTICS.md section 5): primitive missions and input arcs only.
#include "runtime/core/patch_commands.h"

namespace csl::runtime {
namespace {

bool update_mission(CommandContext& ctx, const ast::UpdateCommand& command, MissionId id,
                    const ast::Mission& replacement) {
  const ir::Net& net = ctx.editor.net();
  if (!net.mission(id).is_primitive()) {
    ctx.diagnostics.error(command.target.location,
                          "'" + command.target.text + "' is a composite mission; UPDATE changes only "
                          "primitive missions and input arcs: use DELETE then ADD");
    return false;
  }
  ctx.editor.replace_primitive(id, *replacement.primitive, replacement.name);
  // Non-terminal tasks carry on with the new parameters: republish them.
  const CslState& state = ctx.editor.state();
  for (TaskId t : state.tasks_of(id)) {
    if (!ir::is_terminal(state.task(t).status)) ctx.editor.mark_changed(t);
  }
  return true;
}

bool update_arc(CommandContext& ctx, ir::InputArcId id, const ast::InputArc& replacement) {
  const ir::Net& net = ctx.editor.net();
  const ir::InputArcNode& arc = net.input_arc(id);
  const std::string& mission = net.mission(arc.mission).id;
  const std::string& transition = net.transition(arc.transition).id;
  bool ok = true;
  if (replacement.mission.text != mission) {
    ok = false;
    ctx.diagnostics.error(replacement.mission.location,
                          "UPDATE of IARC '" + arc.id + "' changes its mission from '" + mission + "' to '" +
                              replacement.mission.text + "'; an update keeps an arc's mission and transition: "
                              "DELETE the arc and ADD a new one");
  }
  if (replacement.transition.text != transition) {
    ok = false;
    ctx.diagnostics.error(replacement.transition.location,
                          "UPDATE of IARC '" + arc.id + "' changes its transition from '" + transition +
                              "' to '" + replacement.transition.text + "'; an update keeps an arc's mission and "
                              "transition: DELETE the arc and ADD a new one");
  }
  if (!ok) return false;
  ctx.editor.replace_arc_rule(id, ir::Net::ArcRule{replacement.condition, replacement.action,
                                                   replacement.action_written, ctx.now,
                                                   replacement.clear_signal});
  return true;
}

}  // namespace

bool apply_update(CommandContext& ctx, const ast::UpdateCommand& command) {
  const ir::Net& net = ctx.editor.net();
  const std::string& id = command.target.text;
  std::optional<ir::ElementRef> element = net.find(id);
  if (!element) {
    std::string more = ctx.editor.state().find_task(id).valid()
                           ? "; '" + id + "' is a task: UPDATE changes only primitive missions and input arcs"
                           : "";
    ctx.diagnostics.error(command.target.location, "there is no mission or input arc '" + id + "' to update" + more);
    return false;
  }
  bool wants_mission = std::holds_alternative<ast::Mission>(command.replacement);
  switch (element->kind) {
    case ir::ElementKind::Mission:
      if (!wants_mission) break;
      return update_mission(ctx, command, element->mission(), std::get<ast::Mission>(command.replacement));
    case ir::ElementKind::InputArc:
      if (wants_mission) break;
      return update_arc(ctx, element->input_arc(), std::get<ast::InputArc>(command.replacement));
    case ir::ElementKind::Transition:
    case ir::ElementKind::OutputArc:
    case ir::ElementKind::Token:
    case ir::ElementKind::Task:
      ctx.diagnostics.error(command.target.location,
                            "'" + id + "' is a " + std::string(ir::to_string(element->kind)) +
                                "; UPDATE changes only primitive missions and input arcs: use DELETE then ADD");
      return false;
  }
  ctx.diagnostics.error(command.target.location,
                        "'" + id + "' is a " + std::string(ir::to_string(element->kind)) + " but the UPDATE_ACTION carries " +
                            (wants_mission ? "a MISSION" : "an IARC") + "; the child must be of the same kind");
  return false;
}

}  // namespace csl::runtime
