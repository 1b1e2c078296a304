#include "sim/ccs/ccs.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "ir/state_vocabulary.h"

namespace csl::ccs {
namespace {

constexpr double kLat = 37.0, kLon = -122.0;

ir::TaskRecord visit_task(const std::string& id, double dlat, double dlon) {
  ir::TaskRecord r;
  r.id = id;
  r.mission = "m";
  ast::Primitive prim;
  prim.behavior = ir::Behavior::Travel;
  prim.dimension = 0;
  prim.points.push_back(ast::Point{kLat + dlat, kLon + dlon, std::nullopt, {}});
  r.definition = prim;
  return r;
}

const ir::TaskRecord* find(const std::vector<ir::TaskRecord>& v, const std::string& id) {
  const auto it = std::find_if(v.begin(), v.end(), [&](const ir::TaskRecord& r) { return r.id == id; });
  return it == v.end() ? nullptr : &*it;
}

class CcsTest : public ::testing::Test {
 protected:
  Ccs ccs{sim::LocalFrame(kLat, kLon)};
  ir::TaskState state{"publisher", 0, {visit_task("t1", 0.01, 0), visit_task("t2", 0, 0.05),
                                       visit_task("t3", 0.02, 0)}};
  void heartbeat(double now) {
    ccs.heartbeat(now, AgentStatus{"uav1", {sim::Vec2(0, 0), 1.57}, 20, 100, {}});
    ccs.heartbeat(now, AgentStatus{"uav2", {sim::Vec2(4400, -4000), 1.57}, 20, 100, {}});
  }
};

TEST_F(CcsTest, AssignsEveryTaskWithStepAndCost) {
  ccs.publish(state);
  heartbeat(0);
  ccs.step(0);
  const auto updates = ccs.take_task_updates();
  ASSERT_EQ(updates.size(), 3u);
  const ir::TaskRecord* t1 = find(updates, "t1");
  ASSERT_NE(t1, nullptr);
  EXPECT_EQ(t1->status, ir::TaskStatus::Assigned);
  EXPECT_EQ(t1->agent_id, "uav1");
  EXPECT_EQ(t1->step, 0);
  EXPECT_NEAR(t1->cost, 1110, 20);  // ~0.01 degrees of latitude, almost straight north
  EXPECT_EQ(find(updates, "t2")->agent_id, "uav2");
  EXPECT_EQ(find(updates, "t3")->agent_id, "uav1");
  EXPECT_EQ(find(updates, "t3")->step, 1);
  EXPECT_EQ(ccs.plan("uav1").size(), 2u);
  // Nothing changed: nothing to report.
  heartbeat(1);
  ccs.step(1);
  EXPECT_TRUE(ccs.take_task_updates().empty());
}

TEST_F(CcsTest, DoneTasksAreReportedAndDropped) {
  ccs.publish(state);
  heartbeat(0);
  ccs.step(0);
  (void)ccs.take_task_updates();
  ccs.task_done("t1", 60);
  heartbeat(60);
  ccs.step(60);
  const auto updates = ccs.take_task_updates();
  ASSERT_NE(find(updates, "t1"), nullptr);
  EXPECT_EQ(find(updates, "t1")->status, ir::TaskStatus::Done);
  EXPECT_EQ(find(updates, "t3")->step, 0);  // moved up in uav1's plan
}

TEST_F(CcsTest, ALeavingAgentsTasksAreReallocated) {
  ccs.publish(state);
  heartbeat(0);
  ccs.step(0);
  (void)ccs.take_task_updates();
  ccs.leave("uav2");
  ccs.step(1);
  const auto updates = ccs.take_task_updates();
  ASSERT_NE(find(updates, "t2"), nullptr);
  EXPECT_EQ(find(updates, "t2")->agent_id, "uav1");
}

TEST_F(CcsTest, ASilentAgentTimesOut) {
  ccs.publish(state);
  heartbeat(0);
  ccs.step(0);
  (void)ccs.take_task_updates();
  // uav2 planned ~200 s for t2: gone after 1.5 * 220 + 10 s without a heartbeat.
  ccs.heartbeat(100, AgentStatus{"uav1", {sim::Vec2(0, 0), 1.57}, 20, 100, {}});
  ccs.step(100);
  EXPECT_EQ(ccs.plan("uav2").size(), 1u);
  ccs.heartbeat(400, AgentStatus{"uav1", {sim::Vec2(0, 0), 1.57}, 20, 100, {}});
  ccs.step(400);
  EXPECT_TRUE(ccs.plan("uav2").empty());
  EXPECT_EQ(ccs.plan("uav1").size(), 3u);
}

TEST_F(CcsTest, WithoutAgentsTasksStayTodo) {
  ccs.publish(state);
  ccs.step(0);
  EXPECT_TRUE(ccs.take_task_updates().empty());  // published as todo, still todo
}

// The fleet port converts a definition once; the Ccs plans with the geometry it is given.
TEST_F(CcsTest, PlansWithTheGeometryItIsGivenWithoutRecomputingIt) {
  OpenTasks open;
  sim::TaskGeometry far;
  far.points = {sim::Vec2(0, 20000)};  // 20 km north, whatever the definition says
  open["t1"] = OpenTask{visit_task("t1", 0.01, 0), far};
  ccs.publish(std::move(open));
  ccs.heartbeat(0, AgentStatus{"uav1", {sim::Vec2(0, 0), 1.57}, 20, 100, {}});
  ccs.step(0);
  const auto updates = ccs.take_task_updates();
  const ir::TaskRecord* t1 = find(updates, "t1");
  ASSERT_NE(t1, nullptr);
  EXPECT_GT(t1->cost, 19000);  // the definition's point is 1.1 km away
}

// One TaskUpdates for both CCS kinds: a change of status is stamped with the time it was
// seen, an unchanged allocation is not reported again, done is reported once.
TEST(TaskUpdates, StampsAChangeOfStatusAndReportsEachChangeOnce) {
  TaskUpdates updates;
  ir::TaskRecord published = visit_task("t1", 0, 0);
  published.status_time = 1;
  ir::TaskRecord assigned = published;
  ir::set_assigned(assigned, "uav1", 0, 500);
  updates.report(assigned, &published, 7);
  updates.report(assigned, &published, 8);  // unchanged
  ir::TaskRecord cheaper = assigned;
  cheaper.cost = 400;
  updates.report(cheaper, &published, 9);  // a change of cost alone: not re-stamped
  updates.done("t1", &published, 12);
  updates.done("t1", &published, 13);  // once
  const auto out = updates.take();
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].status_time, 7);
  EXPECT_EQ(out[1].cost, 400);
  EXPECT_EQ(out[1].status_time, 1);  // the record's own
  EXPECT_EQ(out[2].status, ir::TaskStatus::Done);
  EXPECT_EQ(out[2].status_time, 12);
  EXPECT_EQ(out[2].agent_id, "uav1");
  EXPECT_TRUE(updates.take().empty());
  // Back to todo: no agent, no step, no cost.
  ir::TaskRecord todo = assigned;
  ir::set_todo(todo);
  EXPECT_EQ(todo.status, ir::TaskStatus::Todo);
  EXPECT_EQ(todo.agent_id, "");
  EXPECT_EQ(todo.step, ir::kNoStep);
  EXPECT_EQ(todo.cost, 0);
}

TEST_F(CcsTest, ATaskDoneIsStampedWithTheTimeItWasDone) {
  ccs.publish(state);
  heartbeat(0);
  ccs.step(0);
  (void)ccs.take_task_updates();
  heartbeat(5);
  ccs.step(5);
  ccs.task_done("t1", 6.5);
  const auto updates = ccs.take_task_updates();
  const ir::TaskRecord* t1 = find(updates, "t1");
  ASSERT_NE(t1, nullptr);
  EXPECT_EQ(t1->status, ir::TaskStatus::Done);
  EXPECT_EQ(t1->status_time, 6.5);  // not the last step's time (the copies had drifted)
}

}  // namespace
}  // namespace csl::ccs
