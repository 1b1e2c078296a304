#pragma once
// The state documents the engine writes and publishes.
#include "ir/ast.h"
#include "ir/state_documents.h"
#include "runtime/core/csl_state.h"

namespace csl::runtime {

// Every task in creation order; non-terminal tasks of live missions carry their
// mission's primitive as definition. agent_id "publisher", send_time now.
ir::TaskState task_state(const CslState& state, double now);
// Only the tasks created or changed after `since` (status, cancellation, definition by a
// mission update), in creation order. Take state.change_mark() after publishing.
ir::TaskState task_state_since(const CslState& state, TaskChangeMark since, double now);
// Tokens in task creation order.
ir::TokenState token_state(const CslState& state);
// The live controller (canonical order) followed by a TOKEN for each tokened task and a
// TASK for each tokenless non-terminal task of a live mission, in creation order.
ast::MclDocument controller_document(const CslState& state);

}  // namespace csl::runtime
