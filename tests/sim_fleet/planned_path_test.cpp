#include "sim/fleet/planned_path.h"

#include <gtest/gtest.h>

#include <numbers>

#include "sim/geometry/task_geometry.h"

namespace csl::sim {
namespace {

TaskGeometry task(ir::PrimitiveKind kind, std::vector<Vec2> points) {
  TaskGeometry t;
  t.kind = kind;
  t.points = std::move(points);
  return t;
}

TEST(PlannedPath, TravelPathLengthIsTheTaskCost) {
  const Pose from{Vec2(-400, 300), 1};
  for (auto kind : {ir::PrimitiveKind::VisitPoint, ir::PrimitiveKind::VisitLine, ir::PrimitiveKind::SweepArea}) {
    const auto t = task(kind, {{0, 0}, {1200, 0}, {1200, 700}, {200, 900}});
    const PlannedPath path = plan_task_path(t, from, 100);
    EXPECT_FALSE(path.cyclic());
    EXPECT_NEAR(path.length(), task_cost(t, from, 100).total(), 1e-6);
  }
}

TEST(PlannedPath, TrackPathsLoop) {
  const Pose from{Vec2(-400, 300), 1};
  for (auto kind : {ir::PrimitiveKind::LoiterPoint, ir::PrimitiveKind::PatrolLine, ir::PrimitiveKind::PatrolArea}) {
    const auto t = task(kind, {{0, 0}, {1200, 0}, {1200, 700}});
    const PlannedPath path = plan_task_path(t, from, 100);
    EXPECT_TRUE(path.cyclic());
    EXPECT_NEAR(path.legs().front().length(), task_cost(t, from, 100).approach, 1e-6);
    // Far along, it is still going and still on the pattern.
    const PathPosition far = path.advance({}, 1e6);
    EXPECT_FALSE(path.at_end(far));
    EXPECT_GE(far.leg, 1u);
  }
}

TEST(PlannedPath, AdvanceAndProject) {
  const auto t = task(ir::PrimitiveKind::VisitLine, {{0, 0}, {1000, 0}});
  const PlannedPath path = plan_task_path(t, {Vec2(0, 0), 0}, 100);
  const PathPosition p = path.advance({}, 300);
  EXPECT_NEAR(path.pose_at(p).position.x(), 300, 1e-9);
  // Projection of a point beside the line moves forward, at most max_step.
  const PathPosition q = path.project(p, Vec2(320, 15), 50);
  EXPECT_NEAR(path.pose_at(q).position.x(), 320, 1e-6);
  const PathPosition capped = path.project(p, Vec2(900, 0), 50);
  EXPECT_NEAR(path.pose_at(capped).position.x(), 350, 1e-6);
  // Never backwards.
  const PathPosition back = path.project(p, Vec2(100, 0), 50);
  EXPECT_NEAR(path.pose_at(back).position.x(), 300, 1e-6);
  EXPECT_TRUE(path.at_end(path.advance({}, 5000)));
}

}  // namespace
}  // namespace csl::sim
