#include "sim/geometry/task_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/geometry/dubins.h"
#include "sim/geometry/route.h"
#include "sim/geometry/sweep_lanes.h"

namespace csl::sim {
namespace {

using ir::PrimitiveKind;
constexpr double kPi = std::numbers::pi;
constexpr double kR = 100;  // turn radius

TaskGeometry task(PrimitiveKind kind, std::vector<Vec2> points) {
  TaskGeometry t;
  t.kind = kind;
  t.points = std::move(points);
  return t;
}

const Pose kStart{Vec2(-500, -300), 0};

TEST(PolylineLength, SumsTheStraightLegsInOrder) {
  EXPECT_EQ(polyline_length({}), 0);
  EXPECT_EQ(polyline_length({Vec2(5, 5)}), 0);
  EXPECT_DOUBLE_EQ(polyline_length({Vec2(0, 0), Vec2(3, 4), Vec2(3, 10)}), 11);
}

TEST(TaskCost, VisitPointIsTheFreeHeadingApproach) {
  const auto t = task(PrimitiveKind::VisitPoint, {{800, 400}});
  const TaskCost c = task_cost(t, kStart, kR);
  const PointPath p = dubins_to_point(kStart, {800, 400}, kR);
  EXPECT_DOUBLE_EQ(c.approach, p.length);
  EXPECT_EQ(c.execution, 0);
  EXPECT_NEAR((c.end.position - Vec2(800, 400)).norm(), 0, 1e-6);
  EXPECT_DOUBLE_EQ(c.total(), p.length);
}

TEST(TaskCost, StraightVisitLine) {
  const auto t = task(PrimitiveKind::VisitLine, {{0, -300}, {400, -300}, {1000, -300}});
  const TaskCost c = task_cost(t, kStart, kR);
  EXPECT_NEAR(c.approach, 500, 1e-9);
  EXPECT_NEAR(c.execution, 1000, 1e-9);
  EXPECT_NEAR((c.end.position - Vec2(1000, -300)).norm(), 0, 1e-9);
  EXPECT_NEAR(c.end.heading, 0, 1e-12);
}

TEST(TaskCost, VisitLineTurnsBetweenLegs) {
  const std::vector<Vec2> pts = {{0, 0}, {1000, 0}, {1000, 1000}};
  const TaskCost c = task_cost(task(PrimitiveKind::VisitLine, pts), kStart, kR);
  // Leg 1 is straight; leg 2 starts heading east at (1000,0) and must arrive at
  // (1000,1000) heading north: a Dubins path, longer than the leg.
  const double leg2 = dubins_length({pts[1], 0}, {pts[2], kPi / 2}, kR);
  EXPECT_NEAR(c.execution, 1000 + leg2, 1e-9);
  EXPECT_GT(leg2, 1000);
  EXPECT_NEAR(c.approach, dubins_length(kStart, {pts[0], 0}, kR), 1e-9);
  EXPECT_NEAR(c.end.heading, kPi / 2, 1e-12);
}

TEST(TaskCost, SweepAreaFliesEveryLaneJoinedByTurns) {
  const std::vector<Vec2> rect = {{0, 0}, {2000, 0}, {2000, 600}, {0, 600}};
  auto t = task(PrimitiveKind::SweepArea, rect);
  t.width = 150;
  const TaskCost c = task_cost(t, kStart, kR);
  const auto passes = sweep_passes(rect, 150);
  ASSERT_EQ(passes.size(), 4u);
  double lanes = 0;
  for (const auto& pass : passes) for (const Lane& l : pass) lanes += (l.to - l.from).norm();
  EXPECT_NEAR(lanes, 8000, 1e-6);
  // Three turns between lanes 150 m apart with r = 100: each at least a half circle.
  EXPECT_GT(c.execution, lanes + 3 * kPi * kR - 1e-6);
  EXPECT_LT(c.execution, lanes + 3 * (2 * kPi * kR + 300));
  const Route route = task_route(t, kStart, kR);
  EXPECT_NEAR(c.execution, route_length(route, kR), 1e-9);
  EXPECT_NEAR(c.approach, dubins_length(kStart, route.waypoints.front(), kR), 1e-9);
  // The start chosen is the cheapest of the four ways in: from the south-west here.
  EXPECT_LT(route.waypoints.front().position.y(), 300);
  EXPECT_FALSE(route.cyclic);
}

TEST(TaskCost, SweepDefaultWidth) {
  const std::vector<Vec2> rect = {{0, 0}, {2000, 0}, {2000, 1000}, {0, 1000}};
  const auto t = task(PrimitiveKind::SweepArea, rect);
  EXPECT_EQ(sweep_passes(rect, kDefaultSweepWidth).size(), 10u);
  EXPECT_EQ(task_route(t, kStart, kR).waypoints.size(), 20u);
}

TEST(TaskCost, LoiterApproachEndsTangentOnTheCircle) {
  auto t = task(PrimitiveKind::LoiterPoint, {{1500, 900}});
  t.radius = 250;
  const TaskCost c = task_cost(t, kStart, kR);
  EXPECT_EQ(c.execution, 0);
  const Vec2 radial = c.end.position - Vec2(1500, 900);
  EXPECT_NEAR(radial.norm(), 250, 1e-6);
  const Vec2 dir(std::cos(c.end.heading), std::sin(c.end.heading));
  EXPECT_NEAR(dir.dot(radial.normalized()), 0, 1e-9);  // tangent
  // No sampled entry point is much better.
  double best = 1e300;
  for (int i = 0; i < 3600; ++i) {
    const double a = 2 * kPi * i / 3600;
    const Vec2 p = Vec2(1500, 900) + 250 * Vec2(std::cos(a), std::sin(a));
    best = std::min(best, dubins_length(kStart, {p, a + kPi / 2}, kR));
    best = std::min(best, dubins_length(kStart, {p, a - kPi / 2}, kR));
  }
  EXPECT_LE(c.approach, best + 0.5);
}

TEST(TaskCost, LoiterRadiusDefaultsToAndIsAtLeastTheTurnRadius) {
  auto t = task(PrimitiveKind::LoiterPoint, {{0, 0}});
  EXPECT_EQ(loiter_radius(t, kR), kR);
  t.radius = 40;
  EXPECT_EQ(loiter_radius(t, kR), kR);
  t.radius = 300;
  EXPECT_EQ(loiter_radius(t, kR), 300);
}

TEST(TaskCost, PatrolsCostOnlyTheirApproach) {
  const std::vector<Vec2> line = {{0, 0}, {1000, 0}};
  const TaskCost pl = task_cost(task(PrimitiveKind::PatrolLine, line), kStart, kR);
  EXPECT_EQ(pl.execution, 0);
  EXPECT_NEAR(pl.approach, dubins_length(kStart, {line[0], 0}, kR), 1e-9);
  EXPECT_NEAR((pl.end.position - line[0]).norm(), 0, 1e-12);

  const std::vector<Vec2> area = {{0, 0}, {1000, 0}, {1000, 800}};
  const TaskCost pa = task_cost(task(PrimitiveKind::PatrolArea, area), kStart, kR);
  EXPECT_EQ(pa.execution, 0);
  EXPECT_NEAR(pa.approach, dubins_length(kStart, {area[0], 0}, kR), 1e-9);
  const Route r = task_route(task(PrimitiveKind::PatrolArea, area), kStart, kR);
  EXPECT_TRUE(r.cyclic);
  EXPECT_EQ(r.waypoints.size(), 4u);  // closed boundary
  const Route back_and_forth = task_route(task(PrimitiveKind::PatrolLine, line), kStart, kR);
  EXPECT_TRUE(back_and_forth.cyclic);
  ASSERT_EQ(back_and_forth.waypoints.size(), 3u);
  EXPECT_NEAR(back_and_forth.waypoints[2].heading, kPi, 1e-12);  // flown back west
}

TEST(TaskCost, TaskWithoutPointsCostsNothing) {
  const TaskCost c = task_cost(task(PrimitiveKind::SweepArea, {}), kStart, kR);
  EXPECT_EQ(c.total(), 0);
  EXPECT_EQ(c.end.position, kStart.position);
}

}  // namespace
}  // namespace csl::sim
