// Taking in CCS reports: legal status moves only (CSL-SEMANTICS.md section 3).
#include "runtime/core/ccs.h"

#include "tests/runtime_core/helpers.h"

namespace csl::runtime::testing {
namespace {

CcsReport report(const std::string& id, TaskStatus status, const std::string& agent = "uav1") {
  CcsReport r;
  ir::TaskRecord rec;
  rec.id = id;
  rec.status = status;
  rec.agent_id = agent;
  rec.step = 0;
  rec.cost = 12.5;
  r.task_updates.push_back(rec);
  return r;
}

CslState one_task() { return load_or_die(mcl({mission("1"), token("1", "a")})); }

TEST(Ccs, TodoAssignedDoneIsLegal) {
  CslState s = one_task();
  auto r = apply_ccs_report(s, report("a", TaskStatus::Assigned), 1);
  ASSERT_EQ(r.changes.size(), 1u);
  EXPECT_EQ(task_named(s, "a").agent, "uav1");
  EXPECT_EQ(task_named(s, "a").cost, 12.5);
  EXPECT_EQ(task_named(s, "a").status_time, 1);
  apply_ccs_report(s, report("a", TaskStatus::Done), 2);
  EXPECT_EQ(task_named(s, "a").status, TaskStatus::Done);
}

TEST(Ccs, AssignedBackToTodoReleasesTheAgent) {
  CslState s = one_task();
  apply_ccs_report(s, report("a", TaskStatus::Assigned), 1);
  auto r = apply_ccs_report(s, report("a", TaskStatus::Todo), 2);
  ASSERT_EQ(r.changes.size(), 1u);
  EXPECT_EQ(r.changes[0].agent, "uav1");
  EXPECT_EQ(task_named(s, "a").agent, "");
}

TEST(Ccs, TodoToDoneGoesThroughAssigned) {
  CslState s = one_task();
  auto r = apply_ccs_report(s, report("a", TaskStatus::Done), 1);
  ASSERT_EQ(r.changes.size(), 2u);
  EXPECT_EQ(r.changes[0].to, TaskStatus::Assigned);
  EXPECT_EQ(r.changes[1].to, TaskStatus::Done);
}

TEST(Ccs, NeverMovesATerminalTask) {
  CslState s = one_task();
  apply_ccs_report(s, report("a", TaskStatus::Done), 1);
  auto r = apply_ccs_report(s, report("a", TaskStatus::Todo), 2);
  EXPECT_TRUE(r.changes.empty());
  ASSERT_EQ(r.ignored.size(), 1u);
  EXPECT_EQ(task_named(s, "a").status, TaskStatus::Done);
}

TEST(Ccs, NeverTakesCancelledFromTheCcs) {
  CslState s = one_task();
  auto r = apply_ccs_report(s, report("a", TaskStatus::Cancelled), 1);
  EXPECT_TRUE(r.changes.empty());
  EXPECT_EQ(task_named(s, "a").status, TaskStatus::Todo);
}

TEST(Ccs, UnknownTasksAreIgnored) {
  CslState s = one_task();
  std::string before = debug_serialize(s);
  auto r = apply_ccs_report(s, report("zz", TaskStatus::Assigned), 1);
  EXPECT_EQ(r.ignored.size(), 1u);
  EXPECT_EQ(debug_serialize(s), before);
}

TEST(Ccs, ResourceStateReplacesTheStoredOne) {
  CslState s = one_task();
  CcsReport r;
  r.resources = ir::ResourceState{"uav1", 3, {ir::ResourceRecord{}}};
  apply_ccs_report(s, r, 3);
  EXPECT_EQ(s.resources().agent_id, "uav1");
  EXPECT_EQ(s.resources().resources.size(), 1u);
}

}  // namespace
}  // namespace csl::runtime::testing
