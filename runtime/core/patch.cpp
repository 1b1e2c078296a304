#include "runtime/core/patch.h"

#include "ir/checker.h"
#include "runtime/core/patch_commands.h"

namespace csl::runtime {

std::string_view to_string(PatchEffect::Kind kind) {
  switch (kind) {
    case PatchEffect::Kind::DeletedMission: return "deleted-mission";
    case PatchEffect::Kind::DeletedTransition: return "deleted-transition";
    case PatchEffect::Kind::DeletedInputArc: return "deleted-iarc";
    case PatchEffect::Kind::DeletedOutputArc: return "deleted-oarc";
    case PatchEffect::Kind::CancelledTask: return "cancelled-task";
    case PatchEffect::Kind::ReleasedAgent: return "released-agent";
    case PatchEffect::Kind::RemovedToken: return "removed-token";
    case PatchEffect::Kind::CreatedTask: return "created-task";
    case PatchEffect::Kind::AddedToken: return "added-token";
  }
  return "?";
}

PatchResult apply_patch(CslState& state, const ast::RplProgram& program, double now) {
  PatchResult result;
  if (!ir::check_rpl_standalone(program, result.diagnostics, state.net().max_depth())) {
    return result;
  }
  UndoLog undo;
  StateEditor editor(state, &undo);
  Diagnostics warnings;
  for (std::size_t i = 0; i < program.commands.size(); ++i) {
    const ast::Command& command = program.commands[i];
    Diagnostics local;
    CommandContext ctx{editor, now, i + 1, result, local};
    bool ok = std::visit(
        [&](const auto& c) {
          using T = std::decay_t<decltype(c)>;
          if constexpr (std::is_same_v<T, ast::AddCommand>) return apply_add(ctx, c);
          else if constexpr (std::is_same_v<T, ast::DeleteCommand>) return apply_delete(ctx, c);
          else return apply_update(ctx, c);
        },
        command.action);
    std::string where = "command " + std::to_string(i + 1) + " (line " +
                        std::to_string(command.location().line) + "): ";
    if (!ok || local.has_errors()) {
      undo.rollback();
      result.effects.clear();
      result.status_changes.clear();
      for (const Diagnostic& d : local.all()) {
        if (d.severity != Severity::Error) continue;
        Diagnostic& copy = result.diagnostics.report(d.severity, d.location, where + d.message, d.code);
        copy.notes = d.notes;
      }
      result.diagnostics.error(program.location, "the RPL program was not applied; the controller and "
                                                 "state are unchanged");
      return result;
    }
    for (const Diagnostic& d : local.all()) {
      Diagnostic& copy = warnings.report(d.severity, d.location, where + d.message, d.code);
      copy.notes = d.notes;
    }
  }
  result.diagnostics.append(warnings);
  result.applied = true;
  return result;
}

}  // namespace csl::runtime
