#pragma once
#include <gtest/gtest.h>

#include "runtime/core/debug_serialize.h"
#include "runtime/core/firing.h"
#include "runtime/core/patch.h"
#include "runtime/core/csl_state.h"
#include "tests/ir/ast_builders.h"

namespace csl::runtime::testing {
using namespace csl::testing;
using ir::RemoveAction;
using ir::Scope;
using ir::TaskStatus;

inline CslState load_or_die(const ast::MclDocument& doc, double now = 0) {
  Diagnostics d;
  std::optional<CslState> s = CslState::load(doc, now, d);
  EXPECT_TRUE(s) << messages(d);
  return s ? std::move(*s) : CslState();
}

inline const TaskEntry& task_named(const CslState& s, const std::string& id) {
  TaskId t = s.find_task(id);
  EXPECT_TRUE(t.valid()) << id;
  return s.task(t);
}

// Sets a task's status directly through a CCS-like path (test only): todo->assigned->done.
void set_status(CslState& s, const std::string& id, TaskStatus status, double now = 0);

inline PatchResult patch(CslState& s, std::vector<ast::Command> commands, double now = 0) {
  return apply_patch(s, rpl(std::move(commands)), now);
}

}  // namespace csl::runtime::testing
