#pragma once
// Private to runtime/core: one function per RPL command kind, used by apply_patch.
// Each reports its errors into ctx.diagnostics and returns false on error; the caller
// then rolls the whole program back.
#include <string>

#include "ir/ast.h"
#include "runtime/core/patch.h"
#include "runtime/core/state_editor.h"

namespace csl::runtime {

struct CommandContext {
  StateEditor& editor;
  double now;
  std::size_t index;  // 1-based
  PatchResult& result;
  Diagnostics& diagnostics;

  void effect(PatchEffect::Kind kind, std::string id, std::string detail = {}) {
    result.effects.push_back(PatchEffect{kind, index, std::move(id), std::move(detail)});
  }
};

bool apply_add(CommandContext& ctx, const ast::AddCommand& command);
bool apply_delete(CommandContext& ctx, const ast::DeleteCommand& command);
bool apply_update(CommandContext& ctx, const ast::UpdateCommand& command);

// Cancels a non-terminal task: releases its agent, keeps its token.
void cancel_task(CommandContext& ctx, TaskId task);
// "; primitive missions here are: ..." for messages about a wrong mission reference.
std::string mission_hint(const ir::Net& net, const std::string& wrong, bool primitive);

}  // namespace csl::runtime
