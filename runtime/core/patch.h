#pragma once
// RPL application (docs/SEMANTICS.md section 5): commands in order, each sees the ones
// before it; all or nothing. On any error the state is exactly as before (an undo log
// rolls back every change) and the error names the command (index and line).
#include <cstddef>
#include <string>
#include <vector>

#include "ir/ast.h"
#include "runtime/core/csl_state.h"
#include "support/diagnostics.h"

namespace csl::runtime {

// Something a command did besides what it names: the cascade of a DELETE, and the
// tasks a TOKEN/TASK created.
struct PatchEffect {
  enum class Kind {
    DeletedMission, DeletedTransition, DeletedInputArc, DeletedOutputArc,
    CancelledTask, ReleasedAgent, RemovedToken, CreatedTask, AddedToken
  };
  Kind kind = Kind::DeletedMission;
  std::size_t command = 0;  // 1-based index of the command
  std::string id;           // the element or task id
  std::string detail;       // ReleasedAgent: the agent; RemovedToken/CreatedTask/AddedToken: the mission
};

struct PatchResult {
  bool applied = false;
  Diagnostics diagnostics;            // errors (then nothing applied) and warnings
  std::vector<PatchEffect> effects;   // empty unless applied
  std::vector<StatusChange> status_changes;  // cancellations, for the journal
};

// now: the time of the cycle the patch is applied in (section 4 "the clock").
PatchResult apply_patch(CslState& state, const ast::RplProgram& program, double now);

std::string_view to_string(PatchEffect::Kind kind);

}  // namespace csl::runtime
