// Taking in CCS reports: legal status moves only (docs/SEMANTICS.md section 3).
#include "runtime/core/ccs.h"

#include <cmath>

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

// No number out of range enters the state from a CCS report (ir/state_vocabulary.h).
TEST(Ccs, UpdatesWithACostThatIsNotFiniteMetresAreIgnored) {
  CslState s = one_task();
  const std::string before = debug_serialize(s);
  for (double cost : {std::nan(""), HUGE_VAL, -1.0}) {
    CcsReport bad = report("a", TaskStatus::Assigned);
    bad.task_updates[0].cost = cost;
    auto r = apply_ccs_report(s, bad, 1);
    EXPECT_TRUE(r.changes.empty()) << cost;
    ASSERT_EQ(r.ignored.size(), 1u) << cost;
    EXPECT_EQ(debug_serialize(s), before);
  }
}

TEST(Ccs, ResourceRecordsWithNumbersOutOfRangeAreIgnored) {
  CslState s = one_task();
  CcsReport r;
  r.resources = ir::ResourceState{"fleet", 1, {}};
  ir::ResourceRecord good;
  good.agent_id = "uav1";
  good.lat = 35.7;
  ir::ResourceRecord off_globe = good;
  off_globe.agent_id = "uav2";
  off_globe.lat = 91;
  ir::ResourceRecord nan_speed = good;
  nan_speed.agent_id = "uav3";
  nan_speed.velocity = std::nan("");
  ir::ResourceRecord unnamed = good;
  unnamed.agent_id = "";
  r.resources->resources = {good, off_globe, nan_speed, unnamed};
  auto result = apply_ccs_report(s, r, 1);
  ASSERT_EQ(s.resources().resources.size(), 1u);
  EXPECT_EQ(s.resources().resources[0].agent_id, "uav1");
  ASSERT_EQ(result.ignored.size(), 3u);
  EXPECT_EQ(result.ignored[0].task_id, "uav2");
  EXPECT_EQ(result.ignored[0].reason, "RESOURCE 'uav2': lat 91 is not in [-90, 90]");
  EXPECT_EQ(result.ignored[1].reason, "RESOURCE 'uav3': velocity nan is not in [0, 1000]");
  EXPECT_EQ(result.ignored[2].reason, "a RESOURCE has an empty agent_id");
}

TEST(Ccs, ResourceStateReplacesTheStoredOne) {
  CslState s = one_task();
  CcsReport r;
  ir::ResourceRecord record;
  record.agent_id = "uav1";
  r.resources = ir::ResourceState{"uav1", 3, {record}};
  apply_ccs_report(s, r, 3);
  EXPECT_EQ(s.resources().agent_id, "uav1");
  EXPECT_EQ(s.resources().resources.size(), 1u);
}

}  // namespace
}  // namespace csl::runtime::testing
