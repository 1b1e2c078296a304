#include "sim/fleet/vehicle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace csl::sim {
namespace {

using ir::PrimitiveKind;
constexpr double kPi = std::numbers::pi;

PlannedTask visit(std::string id, Vec2 p) {
  PlannedTask t;
  t.id = std::move(id);
  t.geometry.kind = PrimitiveKind::VisitPoint;
  t.geometry.points = {p};
  return t;
}

std::vector<VehicleEvent> run(Vehicle& v, double seconds) {
  std::vector<VehicleEvent> events;
  for (double t = 0; t < seconds; t += 1) v.step(1, events);
  return events;
}

TEST(Vehicle, FliesItsPlanInOrderAndReportsEvents) {
  Vehicle v("uav1", {Vec2(0, 0), 0});
  v.assign_plan({visit("a", {1000, 0}), visit("b", {1000, 1000}), visit("c", {0, 0})});
  const auto events = run(v, 1200);
  ASSERT_EQ(events.size(), 6u);
  const char* order[] = {"a", "a", "b", "b", "c", "c"};
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].task_id, order[i]);
    EXPECT_EQ(events[i].vehicle_id, "uav1");
    EXPECT_EQ(events[i].kind, i % 2 == 0 ? VehicleEventKind::TaskStarted : VehicleEventKind::TaskDone);
    if (i > 0) {
      EXPECT_GE(events[i].time, events[i - 1].time);
    }
  }
  EXPECT_EQ(events[0].time, 0);
  // The first point is 1000 m ahead: done 50 m short of it, at 20 m/s.
  EXPECT_NEAR(events[1].time, 950.0 / 20, 0.2);
  EXPECT_FALSE(v.current_task());
  EXPECT_TRUE(v.plan_ids().empty());
}

TEST(Vehicle, NewPlanKeepsTheCurrentTaskOrSwitches) {
  Vehicle v("uav1", {Vec2(0, 0), 0});
  v.assign_plan({visit("a", {5000, 0}), visit("b", {0, 5000})});
  auto events = run(v, 10);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(*v.current_task(), "a");
  v.assign_plan({visit("a", {5000, 0})});  // same first task: undisturbed, no event
  events = run(v, 10);
  EXPECT_TRUE(events.empty());
  v.assign_plan({visit("b", {0, 5000})});  // reallocated: b starts
  events = run(v, 1);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].task_id, "b");
  EXPECT_EQ(events[0].kind, VehicleEventKind::TaskStarted);
  v.assign_plan({});
  EXPECT_FALSE(v.current_task());
}

TEST(Vehicle, ReplaceGeometryOfTheCurrentTask) {
  Vehicle v("uav1", {Vec2(0, 0), 0});
  v.assign_plan({visit("a", {5000, 0})});
  run(v, 30);
  TaskGeometry moved;
  moved.kind = PrimitiveKind::VisitPoint;
  moved.points = {{600, 400}};
  EXPECT_TRUE(v.replace_geometry("a", moved));
  EXPECT_FALSE(v.replace_geometry("zzz", moved));
  std::vector<VehicleEvent> events;
  for (int i = 0; i < 300 && events.empty(); ++i) v.step(1, events);
  ASSERT_EQ(events.size(), 1u);  // done, never restarted
  EXPECT_EQ(events[0].kind, VehicleEventKind::TaskDone);
  // Within the acceptance radius when done (plus what is left of that 1 s step).
  EXPECT_LE((v.pose().position - Vec2(600, 400)).norm(), kDefaultAcceptanceRadius + 20);
}

TEST(Vehicle, IdleVehicleHoldsACircle) {
  Vehicle v("uav1", {Vec2(0, 0), 0});
  run(v, 600);
  EXPECT_LE(v.pose().position.norm(), 2 * v.params().turn_radius + 1e-6);
  EXPECT_DOUBLE_EQ(v.turn_rate(), v.params().max_turn_rate());
}

TEST(Vehicle, ResourceRecord) {
  const LocalFrame frame(35.7167, -120.7636, 250);
  Vehicle v("uav7", {Vec2(0, 0), kPi / 2});  // heading north
  v.assign_plan({visit("a", {0, 10000})});
  run(v, 100);
  const ir::ResourceRecord r = v.resource_record(frame);
  EXPECT_EQ(r.agent_id, "uav7");
  EXPECT_EQ(r.task_id, "a");
  EXPECT_EQ(r.status, ir::ResourceStatus::Assigned);
  EXPECT_NEAR(r.lat, 35.7167 + 2000 / 111000.0, 2e-4);  // 2 km north
  EXPECT_NEAR(r.lon, -120.7636, 1e-6);
  EXPECT_NEAR(r.alt, 350, 1e-9);
  ASSERT_TRUE(r.yaw);
  EXPECT_NEAR(*r.yaw < 180 ? *r.yaw : *r.yaw - 360, 0, 1e-6);  // north
  EXPECT_EQ(*r.velocity, 20);
  EXPECT_NEAR(*r.battery_level, 100 - 100.0 / 36, 1e-9);
  EXPECT_NEAR(*r.roll, 0, 1e-6);
  EXPECT_FALSE(r.error_message);
}

TEST(Vehicle, RollFollowsTheTurnAndBatteryRunsOut) {
  const LocalFrame frame(0, 0);
  VehicleParams params;
  params.battery_drain_per_second = 1;
  Vehicle v("u", {Vec2(0, 0), 0}, params);
  run(v, 150);
  const ir::ResourceRecord r = v.resource_record(frame);
  EXPECT_EQ(r.status, ir::ResourceStatus::Idle);
  // Idle: left turn at 0.2 rad/s: left wing down, atan(20 * 0.2 / g) ~ 22 degrees.
  EXPECT_NEAR(*r.roll, -std::atan(4 / 9.80665) * 180 / kPi, 1e-9);
  EXPECT_EQ(*r.battery_level, 0);
  EXPECT_TRUE(r.error_message);
}

TEST(Vehicle, RecordsItsTrack) {
  Vehicle v("u", {Vec2(0, 0), 0});
  run(v, 60);
  EXPECT_NEAR(static_cast<double>(v.track().size()), 60, 1);
  EXPECT_NEAR(v.time(), 60, 1e-9);
}

}  // namespace
}  // namespace csl::sim
