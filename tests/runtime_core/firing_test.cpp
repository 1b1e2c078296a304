// Conditions, actions, firing, timers, round robin, fresh ids (docs/SEMANTICS.md section 4).
#include <gmock/gmock.h>

#include "runtime/core/ccs.h"
#include "tests/runtime_core/helpers.h"

namespace csl::runtime::testing {

void set_status(CslState& s, const std::string& id, TaskStatus status, double now) {
  CcsReport r;
  ir::TaskRecord rec;
  rec.id = id;
  rec.status = status;
  rec.agent_id = status == TaskStatus::Todo ? "" : "uav1";
  r.task_updates.push_back(rec);
  apply_ccs_report(s, r, now);
}

namespace {

// 1 --(iarc 5)--> t4 --(oarc 6)--> 2
ast::MclDocument chain(ast::Element arc, std::vector<ast::Element> extra = {}) {
  std::vector<ast::Element> e{mission("1"), mission("2"), transition("4"), std::move(arc), oarc("6", "4", "2")};
  for (auto& x : extra) e.push_back(std::move(x));
  return mcl(std::move(e));
}

TEST(Condition, ScopeTaskNeedsOneTokenedTaskWithStatus) {
  CslState s = load_or_die(chain(iarc("5", "1", "4"), {token("1", "a"), token("1", "b")}));
  EXPECT_FALSE(is_enabled(s, TransitionId(0), 0));
  set_status(s, "b", TaskStatus::Done);
  EXPECT_TRUE(is_enabled(s, TransitionId(0), 0));
}

TEST(Condition, ScopeMissionNeedsAllTokenedTasksAndAtLeastOne) {
  CslState s = load_or_die(chain(iarc("5", "1", "4", TaskStatus::Done, Scope::Mission), {token("1", "a"), token("1", "b")}));
  set_status(s, "a", TaskStatus::Done);
  EXPECT_FALSE(is_enabled(s, TransitionId(0), 0));
  set_status(s, "b", TaskStatus::Done);
  EXPECT_TRUE(is_enabled(s, TransitionId(0), 0));
  CslState empty = load_or_die(chain(iarc("5", "1", "4", TaskStatus::Done, Scope::Mission)));
  EXPECT_FALSE(is_enabled(empty, TransitionId(0), 0));
}

TEST(Condition, LooksOnlyAtTokenedTasks) {
  CslState s = load_or_die(chain(iarc("5", "1", "4", TaskStatus::Done, Scope::Mission), {token("1", "a"), task("1", "b")}));
  set_status(s, "a", TaskStatus::Done);  // b (no token, todo) does not count
  EXPECT_TRUE(is_enabled(s, TransitionId(0), 0));
}

TEST(Timer, HoldsOnceSecondsHavePassedSinceArcAdded) {
  CslState s = load_or_die(chain(timer_arc("5", "1", "4", 300)));
  EXPECT_FALSE(is_enabled(s, TransitionId(0), 299.75));
  EXPECT_TRUE(is_enabled(s, TransitionId(0), 300));
}

TEST(Timer, DoesNotLookAtTokens) {
  CslState s = load_or_die(chain(timer_arc("5", "1", "4", 1)));
  EXPECT_EQ(s.token_count(), 0u);
  EXPECT_TRUE(is_enabled(s, TransitionId(0), 1));
}

TEST(Timer, ReferenceIsLaterOfArcUpdateAndLastFiring) {
  CslState s = load_or_die(chain(timer_arc("5", "1", "4", 10)));
  ASSERT_EQ(fire(s, 10).size(), 1u);        // ref becomes 10 (last firing)
  EXPECT_FALSE(is_enabled(s, TransitionId(0), 19.75));
  EXPECT_TRUE(is_enabled(s, TransitionId(0), 20));
  ASSERT_TRUE(patch(s, {update("5", timer_node("5", "1", "4", 10))}, 15).applied);  // ref becomes 15
  EXPECT_FALSE(is_enabled(s, TransitionId(0), 20));
  EXPECT_TRUE(is_enabled(s, TransitionId(0), 25));
}

TEST(Clock, InitialControllerCountsAsAddedAtTimeZero) {
  CslState s = load_or_die(chain(timer_arc("5", "1", "4", 0.5), {token("1", "a")}));
  EXPECT_EQ(task_named(s, "a").creation_time, 0);
  EXPECT_FALSE(is_enabled(s, TransitionId(0), 0.25));
  EXPECT_TRUE(is_enabled(s, TransitionId(0), 0.5));
}

TEST(Firing, TransitionWithoutInputArcsNeverFires) {
  CslState s = load_or_die(mcl({mission("2"), transition("4"), oarc("6", "4", "2")}));
  EXPECT_TRUE(fire(s, 100).empty());
}

TEST(Firing, EveryInputArcMustHold) {
  CslState s = load_or_die(mcl({mission("1"), mission("3"), mission("2"), transition("4"), iarc("5", "1", "4"),
                                iarc("7", "3", "4"), oarc("6", "4", "2"), token("1", "a"), token("3", "b")}));
  set_status(s, "a", TaskStatus::Done);
  EXPECT_TRUE(fire(s, 0).empty());
  set_status(s, "b", TaskStatus::Done);
  EXPECT_EQ(fire(s, 0).size(), 1u);
}

TEST(Firing, RemoveOneTakesOldestSatisfyingTask) {
  CslState s = load_or_die(chain(iarc("5", "1", "4"), {token("1", "a"), token("1", "b"), token("1", "c")}));
  set_status(s, "c", TaskStatus::Done);
  set_status(s, "b", TaskStatus::Done);
  auto f = fire(s, 0);
  ASSERT_EQ(f.size(), 1u);
  ASSERT_EQ(f[0].removed.size(), 1u);
  EXPECT_EQ(f[0].removed[0].task_id, "b");  // oldest done, not the oldest overall (a)
  EXPECT_TRUE(task_named(s, "a").token);
}

TEST(Firing, RemoveOneFallsBackToOldestTokenedTask) {
  CslState s = load_or_die(chain(timer_arc("5", "1", "4", 1), {token("1", "a"), token("1", "b")}));
  set_status(s, "a", TaskStatus::Done);
  auto f = fire(s, 1);
  ASSERT_EQ(f[0].removed.size(), 1u);
  EXPECT_EQ(f[0].removed[0].task_id, "a");
}

TEST(Firing, RemoveAllTakesEveryToken) {
  CslState s = load_or_die(chain(iarc("5", "1", "4", TaskStatus::Done, Scope::Task, RemoveAction::All),
                                 {token("1", "a"), token("1", "b"), token("1", "c")}));
  set_status(s, "a", TaskStatus::Done);
  auto f = fire(s, 0);
  ASSERT_EQ(f[0].removed.size(), 3u);
  EXPECT_EQ(s.tokens(s.net().find_mission("1")).total, 0u);
}

TEST(Firing, RemovingATokenNeverChangesTheTask) {
  CslState s = load_or_die(chain(iarc("5", "1", "4"), {token("1", "a")}));
  set_status(s, "a", TaskStatus::Done);
  fire(s, 0);
  const TaskEntry& a = task_named(s, "a");
  EXPECT_FALSE(a.token);
  EXPECT_EQ(a.status, TaskStatus::Done);
  EXPECT_EQ(a.agent, "uav1");
}

TEST(Firing, OutputArcsCreateTasksWithTokensInAddedOrder) {
  CslState s = load_or_die(mcl({mission("1"), mission("2"), mission("3"), transition("4"), timer_arc("5", "1", "4", 1),
                                oarc("7", "4", "3"), oarc("6", "4", "2")}));
  auto f = fire(s, 1);
  ASSERT_EQ(f[0].created.size(), 2u);
  EXPECT_EQ(f[0].created[0].mission_id, "3");
  EXPECT_EQ(f[0].created[1].mission_id, "2");
  const TaskEntry& t = s.task(f[0].created[0].task);
  EXPECT_TRUE(t.token);
  EXPECT_EQ(t.status, TaskStatus::Todo);
  EXPECT_EQ(t.creation_time, 1);
}

ast::MclDocument three_timers() {
  return mcl({mission("1"), transition("a"), transition("b"), transition("c"), timer_arc("ia", "1", "a", 1),
              timer_arc("ib", "1", "b", 1), timer_arc("ic", "1", "c", 1)});
}

TEST(Firing, AtMostOnePerCycleByDefault) {
  CslState s = load_or_die(three_timers());
  EXPECT_EQ(fire(s, 1).size(), 1u);
}

TEST(Firing, SettingAllowsMoreFiringsEachTransitionOnce) {
  CslState s = load_or_die(three_timers());
  EXPECT_EQ(fire(s, 1, 10).size(), 3u);
}

TEST(RoundRobin, ScanStartsAfterTheTransitionThatFiredLast) {
  CslState s = load_or_die(three_timers());
  EXPECT_EQ(fire(s, 1)[0].transition_id, "a");
  EXPECT_EQ(fire(s, 1)[0].transition_id, "b");
  EXPECT_EQ(fire(s, 1)[0].transition_id, "c");
}

TEST(RoundRobin, NoTransitionStarves) {
  // Two always-enabled transitions: both must keep firing.
  CslState s = load_or_die(mcl({mission("1"), transition("a"), transition("b"), iarc("ia", "1", "a", TaskStatus::Todo),
                                iarc("ib", "1", "b", TaskStatus::Todo), oarc("oa", "a", "1"), oarc("ob", "b", "1"),
                                token("1", "t")}));
  std::map<std::string, int> fired;
  for (int k = 0; k < 20; ++k) {
    for (const Firing& f : fire(s, k * 0.25)) ++fired[f.transition_id];
  }
  EXPECT_EQ(fired["a"], 10);
  EXPECT_EQ(fired["b"], 10);
}

TEST(Ids, CreatedTaskIdsAreFresh) {
  CslState s = load_or_die(chain(timer_arc("5", "1", "4", 1), {token("1", "1"), task("1", "2")}));
  auto f = fire(s, 1);
  EXPECT_EQ(f[0].created[0].task_id, "3");  // 1 and 2 are taken
}

TEST(Ids, CreatedTaskIdsAreNeverReused) {
  CslState s = load_or_die(chain(timer_arc("5", "1", "4", 1)));
  std::set<std::string> seen;
  for (int k = 1; k <= 20; ++k) {
    for (const Firing& f : fire(s, k)) {
      for (const CreatedTask& c : f.created) EXPECT_TRUE(seen.insert(c.task_id).second);
    }
    if (k == 10) {
      ASSERT_TRUE(patch(s, {del("2", ir::ElementKind::Mission)}, k).applied);  // its tasks stay as history
    }
    if (k == 11) {
      ASSERT_TRUE(patch(s, {add(mission("2")), add(oarc("6", "4", "2"))}, k).applied);
    }
  }
  EXPECT_EQ(seen.size(), 19u);  // k=10: the oarc is still there; k=11..20 after re-adding
}

}  // namespace
}  // namespace csl::runtime::testing
