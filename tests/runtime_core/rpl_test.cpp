// RPL application (docs/SEMANTICS.md section 5), one test per rule.
#include <gmock/gmock.h>

#include "ir/net.h"
#include "ir/ast_dump.h"
#include "runtime/core/export.h"
#include "tests/runtime_core/helpers.h"

namespace csl::runtime::testing {
namespace {
using ::testing::HasSubstr;
using Kind = PatchEffect::Kind;

ast::MclDocument base() {
  return mcl({mission("1"), mission("2"), transition("4"), iarc("5", "1", "4"), oarc("6", "4", "2"),
              composite("10", {mission("11")}), token("1", "a"), task("1", "b")});
}

bool has_effect(const PatchResult& r, Kind kind, const std::string& id) {
  for (const PatchEffect& e : r.effects) {
    if (e.kind == kind && e.id == id) return true;
  }
  return false;
}

TEST(Rpl, NullControllerPlusRplEqualsLoadedController) {
  CslState null;
  PatchResult r = patch(null, {add(mission("1")), add(mission("2")), add(transition("4")), add(iarc("5", "1", "4")),
                               add(oarc("6", "4", "2")), add(composite("10", {mission("11")})), add(token("1", "a")),
                               add(task("1", "b"))});
  ASSERT_TRUE(r.applied) << messages(r.diagnostics);
  CslState loaded = load_or_die(base());
  EXPECT_EQ(ast::dump(ast::Document{controller_document(null)}, false),
            ast::dump(ast::Document{controller_document(loaded)}, false));
}

TEST(Rpl, CommandsSeeTheCommandsBeforeThem) {
  CslState s = load_or_die(base());
  PatchResult r = patch(s, {add(mission("3")), add(transition("8")), add(iarc("9", "3", "8")), add(token("3", "x"))});
  ASSERT_TRUE(r.applied) << messages(r.diagnostics);
  EXPECT_TRUE(task_named(s, "x").token);
}

TEST(Rpl, FailedProgramLeavesStateUnchanged) {
  CslState s = load_or_die(base());
  set_status(s, "a", TaskStatus::Assigned);
  std::string before = debug_serialize(s);
  PatchResult r = patch(s, {add(mission("3")), del("1"), update("11", mission_node("11", square())),
                            add(token("2", "fresh")), del("10"), add(iarc("5", "2", "4")),
                            add(iarc("7", "99", "4"))});
  EXPECT_FALSE(r.applied);
  EXPECT_TRUE(r.effects.empty());
  EXPECT_EQ(debug_serialize(s), before);
}

TEST(Rpl, ErrorNamesCommandIndexAndLine) {
  CslState s = load_or_die(base());
  PatchResult r = patch(s, {add(mission("3"), std::nullopt, 2), add(iarc("7", "99", "4"), std::nullopt, 5)});
  EXPECT_FALSE(r.applied);
  EXPECT_THAT(messages(r.diagnostics), HasSubstr("command 2 (line 5): unknown mission '99' in IARC '7'"));
  EXPECT_THAT(messages(r.diagnostics), HasSubstr("was not applied"));
}

TEST(Rpl, AddOfAnExistingElementIsError) {
  CslState s = load_or_die(base());
  EXPECT_THAT(messages(patch(s, {add(transition("1"))}).diagnostics),
              HasSubstr("duplicate id '1': already used by MISSION"));
}

TEST(Rpl, AddIntoACompositeParent) {
  CslState s = load_or_die(base());
  ASSERT_TRUE(patch(s, {add(mission("12"), std::string("10"))}).applied);
  EXPECT_EQ(s.net().mission(s.net().find_mission("12")).parent, s.net().find_mission("10"));
  EXPECT_THAT(messages(patch(s, {add(mission("13"), std::string("1"))}).diagnostics),
              HasSubstr("parent '1' is a primitive mission"));
}

TEST(Rpl, TokenWithANewTaskIdCreatesTheTask) {
  CslState s = load_or_die(base());
  PatchResult r = patch(s, {add(token("2", "n"))}, 3);
  ASSERT_TRUE(r.applied);
  EXPECT_TRUE(task_named(s, "n").token);
  EXPECT_EQ(task_named(s, "n").creation_time, 3);
  EXPECT_TRUE(has_effect(r, Kind::CreatedTask, "n"));
}

TEST(Rpl, TokenOnAnExistingTaskWithoutTokenGivesItOne) {
  CslState s = load_or_die(base());
  ASSERT_TRUE(patch(s, {add(token("1", "b"))}).applied);
  EXPECT_TRUE(task_named(s, "b").token);
}

TEST(Rpl, TokenOnATaskThatHoldsOneIsError) {
  CslState s = load_or_die(base());
  EXPECT_THAT(messages(patch(s, {add(token("1", "a"))}).diagnostics), HasSubstr("already holds a token"));
}

TEST(Rpl, TokenNamingAnotherMissionsTaskIsError) {
  CslState s = load_or_die(base());
  EXPECT_THAT(messages(patch(s, {add(token("2", "b"))}).diagnostics),
              HasSubstr("task 'b' belongs to mission '1', not '2'"));
}

TEST(Rpl, TaskCreatesATaskWithoutToken) {
  CslState s = load_or_die(base());
  ASSERT_TRUE(patch(s, {add(task("2", "n"))}).applied);
  EXPECT_FALSE(task_named(s, "n").token);
  EXPECT_THAT(messages(patch(s, {add(task("2", "n"))}).diagnostics), HasSubstr("task id 'n' is already used"));
}

TEST(Rpl, TokenInACompositeMissionIsError) {
  CslState s = load_or_die(base());
  EXPECT_THAT(messages(patch(s, {add(token("10", "n"))}).diagnostics), HasSubstr("composite mission '10'"));
}

TEST(Rpl, DeleteOfAnAmbiguousIdWithoutKindIsError) {
  CslState s = load_or_die(mcl({mission("1"), token("1", "1")}));
  EXPECT_THAT(messages(patch(s, {del("1")}).diagnostics),
              HasSubstr("id '1' names both a MISSION and a task; say which with kind=\"MISSION\" or kind=\"TASK\""));
}

TEST(Rpl, DeleteKindPicksTheIdSpace) {
  CslState s = load_or_die(mcl({mission("1"), token("1", "1")}));
  ASSERT_TRUE(patch(s, {del("1", ir::ElementKind::Token)}).applied);
  EXPECT_FALSE(task_named(s, "1").token);
  EXPECT_TRUE(s.net().find("1"));
  EXPECT_THAT(messages(patch(s, {del("1", ir::ElementKind::Transition)}).diagnostics),
              HasSubstr("'1' is a MISSION, not a TRANSITION"));
}

TEST(Rpl, DeleteMissionCascades) {
  CslState s = load_or_die(base());
  set_status(s, "a", TaskStatus::Assigned);
  PatchResult r = patch(s, {del("1")}, 7);
  ASSERT_TRUE(r.applied);
  EXPECT_TRUE(has_effect(r, Kind::DeletedMission, "1"));
  EXPECT_TRUE(has_effect(r, Kind::DeletedInputArc, "5"));
  EXPECT_TRUE(has_effect(r, Kind::RemovedToken, "a"));
  EXPECT_TRUE(has_effect(r, Kind::CancelledTask, "a"));
  EXPECT_TRUE(has_effect(r, Kind::CancelledTask, "b"));
  EXPECT_TRUE(has_effect(r, Kind::ReleasedAgent, "a"));
  EXPECT_EQ(task_named(s, "a").status, TaskStatus::Cancelled);
  EXPECT_EQ(task_named(s, "a").agent, "");
  EXPECT_EQ(r.status_changes.size(), 2u);
  EXPECT_TRUE(s.net().find("4"));  // the transition stays
}

TEST(Rpl, DeleteCompositeDeletesItsSubtree) {
  CslState s = load_or_die(base());
  ASSERT_TRUE(patch(s, {del("10")}).applied);
  EXPECT_FALSE(s.net().find("11"));
}

TEST(Rpl, DeleteTransitionDeletesItsArcs) {
  CslState s = load_or_die(base());
  PatchResult r = patch(s, {del("4")});
  ASSERT_TRUE(r.applied);
  EXPECT_FALSE(s.net().find("5"));
  EXPECT_FALSE(s.net().find("6"));
  EXPECT_TRUE(task_named(s, "a").token);
}

TEST(Rpl, DeleteTokenRemovesOnlyTheToken) {
  CslState s = load_or_die(base());
  ASSERT_TRUE(patch(s, {del("a", ir::ElementKind::Token)}).applied);
  EXPECT_FALSE(task_named(s, "a").token);
  EXPECT_EQ(task_named(s, "a").status, TaskStatus::Todo);
  EXPECT_THAT(messages(patch(s, {del("b", ir::ElementKind::Token)}).diagnostics), HasSubstr("holds no token"));
}

TEST(Rpl, DeleteTaskKeepsItsToken) {
  CslState s = load_or_die(base());
  set_status(s, "a", TaskStatus::Assigned);
  PatchResult r = patch(s, {del("a", ir::ElementKind::Task)});
  ASSERT_TRUE(r.applied);
  EXPECT_EQ(task_named(s, "a").status, TaskStatus::Cancelled);
  EXPECT_TRUE(task_named(s, "a").token);
  EXPECT_TRUE(has_effect(r, Kind::ReleasedAgent, "a"));
}

TEST(Rpl, CancelledTaskCanFireOnStatusCancelled) {
  CslState s = load_or_die(mcl({mission("1"), mission("2"), transition("4"), iarc("5", "1", "4", TaskStatus::Cancelled),
                                oarc("6", "4", "2"), token("1", "a")}));
  ASSERT_TRUE(patch(s, {del("a")}).applied);  // a bare task id cancels the task
  EXPECT_EQ(fire(s, 0).size(), 1u);
}

TEST(Rpl, DeleteOfADoneTaskIsAWarning) {
  CslState s = load_or_die(base());
  set_status(s, "a", TaskStatus::Done);
  std::string before = debug_serialize(s);
  PatchResult r = patch(s, {del("a", ir::ElementKind::Task)});
  EXPECT_TRUE(r.applied);
  EXPECT_EQ(r.diagnostics.warning_count(), 1u);
  EXPECT_THAT(messages(r.diagnostics), HasSubstr("task 'a' is already done; deleting it changes nothing"));
  EXPECT_EQ(debug_serialize(s), before);
}

TEST(Rpl, TerminalTasksStayAfterTheirMissionIsDeleted) {
  CslState s = load_or_die(base());
  set_status(s, "a", TaskStatus::Done);
  ASSERT_TRUE(patch(s, {del("1")}).applied);
  EXPECT_EQ(task_named(s, "a").status, TaskStatus::Done);
  EXPECT_EQ(task_named(s, "a").mission_id, "1");
}

TEST(Rpl, UpdateMissionKeepsTasksIdsStatusAndAgents) {
  CslState s = load_or_die(base());
  set_status(s, "a", TaskStatus::Assigned);
  TaskChangeMark mark = s.change_mark();
  ASSERT_TRUE(patch(s, {update("1", mission_node("1", square()))}).applied);
  EXPECT_EQ(task_named(s, "a").status, TaskStatus::Assigned);
  EXPECT_EQ(task_named(s, "a").agent, "uav1");
  EXPECT_EQ(s.net().mission(s.net().find_mission("1")).primitive->dimension, 2);
  EXPECT_EQ(task_state_since(s, mark, 0).tasks.size(), 2u);  // both republished with the new definition
}

TEST(Rpl, UpdateArcRestartsItsTimer) {
  CslState s = load_or_die(mcl({mission("1"), transition("4"), timer_arc("5", "1", "4", 10)}));
  ASSERT_TRUE(patch(s, {update("5", timer_node("5", "1", "4", 10))}, 8).applied);
  EXPECT_FALSE(is_enabled(s, TransitionId(0), 10));
  EXPECT_TRUE(is_enabled(s, TransitionId(0), 18));
}

TEST(Rpl, UpdateThatChangesAnArcsMissionIsError) {
  CslState s = load_or_die(base());
  EXPECT_THAT(messages(patch(s, {update("5", iarc_node("5", "2", "4"))}).diagnostics),
              HasSubstr("changes its mission from '1' to '2'; an update keeps an arc's mission and transition: "
                        "DELETE the arc and ADD a new one"));
}

TEST(Rpl, UpdateOfAnythingElseSaysDeleteThenAdd) {
  CslState s = load_or_die(base());
  EXPECT_THAT(messages(patch(s, {update("4", iarc_node("4", "1", "4"))}).diagnostics),
              HasSubstr("'4' is a TRANSITION; UPDATE changes only primitive missions and input arcs: use DELETE then ADD"));
  ast::Mission m = mission_node("10");
  EXPECT_THAT(messages(patch(s, {update("10", m)}).diagnostics),
              HasSubstr("'10' is a composite mission; UPDATE changes only primitive missions and input arcs: use DELETE then ADD"));
}

TEST(Rpl, UpdateIsNotDeleteAndAdd) {
  CslState a = load_or_die(base());
  CslState b = load_or_die(base());
  set_status(a, "a", TaskStatus::Assigned);
  set_status(b, "a", TaskStatus::Assigned);
  ASSERT_TRUE(patch(a, {update("1", mission_node("1", square()))}).applied);
  ASSERT_TRUE(patch(b, {del("1"), add(mission("1", square()))}).applied);
  EXPECT_EQ(task_named(a, "a").status, TaskStatus::Assigned);
  EXPECT_EQ(task_named(b, "a").status, TaskStatus::Cancelled);
}

}  // namespace
}  // namespace csl::runtime::testing
