#include "sim/fleet/fleet.h"

#include <gtest/gtest.h>

namespace csl::sim {
namespace {

PlannedTask visit(std::string id, Vec2 p) {
  PlannedTask t;
  t.id = std::move(id);
  t.geometry.kind = ir::PrimitiveKind::VisitPoint;
  t.geometry.points = {p};
  return t;
}

TEST(Fleet, JoinLeaveFind) {
  Fleet fleet(LocalFrame(35.7, -120.7));
  ASSERT_NE(fleet.join("a", {Vec2(0, 0), 0}), nullptr);
  EXPECT_EQ(fleet.join("a", {Vec2(5, 5), 0}), nullptr);  // id taken
  ASSERT_NE(fleet.join_at("b", {35.71, -120.7, 0}, 90), nullptr);
  const Vehicle* b = fleet.find("b");
  ASSERT_NE(b, nullptr);
  EXPECT_NEAR(b->pose().position.y(), 1109, 2);
  EXPECT_NEAR(b->pose().heading, 0, 1e-12);  // yaw 90: east
  EXPECT_TRUE(fleet.leave("a"));
  EXPECT_FALSE(fleet.leave("a"));
  EXPECT_EQ(fleet.find("a"), nullptr);
  EXPECT_EQ(fleet.vehicles().size(), 1u);
}

TEST(Fleet, StepsEveryVehicleAndOrdersEvents) {
  Fleet fleet(LocalFrame(35.7, -120.7));
  fleet.join("far", {Vec2(0, 0), 0})->assign_plan({visit("t1", {2000, 0})});
  fleet.join("near", {Vec2(0, 100), 0})->assign_plan({visit("t2", {600, 100})});
  std::vector<VehicleEvent> all;
  for (int i = 0; i < 200; ++i) {
    auto events = fleet.step(1);
    all.insert(all.end(), events.begin(), events.end());
  }
  EXPECT_NEAR(fleet.time(), 200, 1e-9);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[2].task_id, "t2");  // the near one is done first
  EXPECT_EQ(all[2].kind, VehicleEventKind::TaskDone);
  EXPECT_EQ(all[3].task_id, "t1");
  // A vehicle joining later starts at the fleet's time.
  Vehicle* late = fleet.join("late", {Vec2(0, 0), 0});
  EXPECT_NEAR(late->time(), 200, 1e-9);
  const ir::ResourceState state = fleet.resource_state("ccs");
  EXPECT_EQ(state.agent_id, "ccs");
  EXPECT_NEAR(state.send_time, 200, 1e-9);
  ASSERT_EQ(state.resources.size(), 3u);
  EXPECT_EQ(state.resources[0].agent_id, "far");
}

}  // namespace
}  // namespace csl::sim
