// State exports: Task_State (full and incremental), Token_State, controller document.
#include "runtime/core/export.h"

#include "ir/ast_dump.h"
#include "runtime/core/ccs.h"
#include "tests/runtime_core/helpers.h"

namespace csl::runtime::testing {
namespace {

TEST(Export, TaskStateCarriesDefinitionsOfNonTerminalTasks) {
  CslState s = load_or_die(mcl({mission("1"), token("1", "a"), task("1", "b")}));
  set_status(s, "b", TaskStatus::Done);
  ir::TaskState ts = task_state(s, 5);
  ASSERT_EQ(ts.tasks.size(), 2u);
  EXPECT_EQ(ts.agent_id, "publisher");
  EXPECT_EQ(ts.send_time, 5);
  EXPECT_TRUE(ts.tasks[0].definition.has_value());
  EXPECT_FALSE(ts.tasks[1].definition.has_value());
  EXPECT_EQ(ts.tasks[0].mission, "1");
}

TEST(Export, IncrementalTaskStateHasOnlyChangedTasks) {
  CslState s = load_or_die(mcl({mission("1"), token("1", "a"), token("1", "b"), token("1", "c")}));
  TaskChangeMark mark = s.change_mark();
  EXPECT_TRUE(task_state_since(s, mark, 0).tasks.empty());
  set_status(s, "b", TaskStatus::Assigned);
  set_status(s, "b", TaskStatus::Done);
  ir::TaskState changed = task_state_since(s, mark, 0);
  ASSERT_EQ(changed.tasks.size(), 1u);
  EXPECT_EQ(changed.tasks[0].id, "b");
  EXPECT_EQ(task_state_since(s, TaskChangeMark{}, 0).tasks.size(), 3u);
}

TEST(Export, TokenStateListsTokensInCreationOrder) {
  CslState s = load_or_die(mcl({mission("1"), mission("2"), task("1", "x"), token("2", "b"), token("1", "a")}));
  ir::TokenState t = token_state(s);
  ASSERT_EQ(t.tokens.size(), 2u);
  EXPECT_EQ(t.tokens[0].task, "b");
  EXPECT_EQ(t.tokens[1].task, "a");
}

TEST(Export, ControllerDocumentReloadsToTheSameController) {
  CslState s = load_or_die(mcl({composite("10", {mission("1"), transition("4")}), mission("2"), iarc("5", "1", "4"),
                                oarc("6", "4", "2"), token("1", "a"), task("2", "b")}));
  ast::MclDocument doc = controller_document(s);
  CslState again = load_or_die(doc);
  EXPECT_EQ(ast::dump(ast::Document{controller_document(again)}, false), ast::dump(ast::Document{doc}, false));
}

}  // namespace
}  // namespace csl::runtime::testing
