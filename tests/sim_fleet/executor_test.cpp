#include "sim/fleet/task_executor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flight.h"
#include "sim/geometry/route.h"

namespace csl::sim {
namespace {

using ir::PrimitiveKind;
using testing::distance_to_track;
using testing::fly;
constexpr double kPi = std::numbers::pi;

TaskGeometry task(PrimitiveKind kind, std::vector<Vec2> points) {
  TaskGeometry t;
  t.kind = kind;
  t.points = std::move(points);
  return t;
}

const VehicleParams kParams;  // 20 m/s, r = 100 m
const Pose kStart{Vec2(-800, -600), kPi / 2};

void expect_limits_kept(const testing::Flight& flight) {
  for (const double rate : flight.rates) EXPECT_LE(std::abs(rate), kParams.max_turn_rate() + 1e-12);
  for (std::size_t i = 1; i < flight.poses.size(); ++i) {
    const double step = (flight.poses[i].position - flight.poses[i - 1].position).norm();
    EXPECT_NEAR(step, kParams.speed * kIntegrationStep, 1e-3);
  }
}

TEST(Executor, VisitPointIsDoneWithinTheAcceptanceRadius) {
  const auto t = task(PrimitiveKind::VisitPoint, {{1500, 700}});
  TaskExecutor ex(t, kStart, kParams);
  const auto flight = fly(ex, kStart, kParams, 3600);
  ASSERT_GE(flight.done_after, 0);
  EXPECT_LE((flight.poses.back().position - Vec2(1500, 700)).norm(), kDefaultAcceptanceRadius + 1e-9);
  // It flew (about) the planned path: the planned length minus the acceptance radius.
  const double flown = flight.done_after * kParams.speed;
  const double planned = task_cost(t, kStart, kParams.turn_radius).total();
  EXPECT_NEAR(flown, planned - kDefaultAcceptanceRadius, 10);
  expect_limits_kept(flight);
}

TEST(Executor, VisitPointBehindTheVehicle) {
  // The point is 150 m behind: the vehicle must turn round first.
  const auto t = task(PrimitiveKind::VisitPoint, {{-800, -750}});
  ExecutorOptions options;
  options.acceptance_radius = 10;
  TaskExecutor ex(t, kStart, kParams, options);
  const auto flight = fly(ex, kStart, kParams, 600);
  ASSERT_GE(flight.done_after, 0);
  EXPECT_LE(distance_to_track(Vec2(-800, -750), flight.poses), 10 + kParams.speed * kIntegrationStep);
}

TEST(Executor, VisitLineIsDoneAtItsEnd) {
  const std::vector<Vec2> line = {{0, 0}, {1500, 0}, {1500, 1200}, {300, 1500}};
  TaskExecutor ex(task(PrimitiveKind::VisitLine, line), kStart, kParams);
  const auto flight = fly(ex, kStart, kParams, 3600);
  ASSERT_GE(flight.done_after, 0);
  EXPECT_LE((flight.poses.back().position - line.back()).norm(), 5);
  for (const Vec2& p : line) EXPECT_LE(distance_to_track(p, flight.poses), 5);
  expect_limits_kept(flight);
}

void expect_sweep_covers(const std::vector<Vec2>& polygon, double width) {
  auto t = task(PrimitiveKind::SweepArea, polygon);
  t.width = width;
  TaskExecutor ex(t, kStart, kParams);
  const auto flight = fly(ex, kStart, kParams, 4 * 3600);
  ASSERT_GE(flight.done_after, 0);
  expect_limits_kept(flight);
  // Every point of a grid inside the polygon is within width/2 of the flown track.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const Vec2& v : polygon) {
    x0 = std::min(x0, v.x()); x1 = std::max(x1, v.x());
    y0 = std::min(y0, v.y()); y1 = std::max(y1, v.y());
  }
  int checked = 0;
  double worst = 0;
  for (double x = x0; x <= x1; x += (x1 - x0) / 40) {
    for (double y = y0; y <= y1; y += (y1 - y0) / 40) {
      bool in = false;
      for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Vec2 &a = polygon[i], &b = polygon[j];
        if ((a.y() > y) != (b.y() > y) && x < (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x()) in = !in;
      }
      if (!in) continue;
      ++checked;
      worst = std::max(worst, distance_to_track(Vec2(x, y), flight.poses));
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_LE(worst, width / 2) << "worst grid point distance";
}

TEST(Executor, SweepCoversARectangle) {
  expect_sweep_covers({{0, 0}, {1500, 0}, {1500, 800}, {0, 800}}, 120);
}

TEST(Executor, SweepCoversAConcavePolygon) {
  expect_sweep_covers({{0, 0}, {1600, 0}, {1600, 1000}, {1100, 1000}, {1100, 350},
                       {500, 350}, {500, 1000}, {0, 1000}}, 150);
}

TEST(Executor, SweepCoversARotatedQuadrilateral) {
  expect_sweep_covers({{0, 0}, {1400, 500}, {1000, 1400}, {-300, 900}}, 200);
}

TEST(Executor, LoiterCirclesForEver) {
  auto t = task(PrimitiveKind::LoiterPoint, {{1000, 1000}});
  t.radius = 250;
  TaskExecutor ex(t, kStart, kParams);
  const auto flight = fly(ex, kStart, kParams, 3 * 3600);
  EXPECT_LT(flight.done_after, 0);
  EXPECT_FALSE(ex.done());
  // After the approach, on the circle.
  const double approach_time = task_cost(t, kStart, kParams.turn_radius).approach / kParams.speed;
  const std::size_t first = static_cast<std::size_t>((approach_time + 60) / kIntegrationStep);
  for (std::size_t i = first; i < flight.poses.size(); i += 10) {
    EXPECT_NEAR((flight.poses[i].position - Vec2(1000, 1000)).norm(), 250, 3);
  }
  expect_limits_kept(flight);
}

TEST(Executor, PatrolLineGoesBackAndForthForEver) {
  const std::vector<Vec2> line = {{0, 0}, {2000, 0}};
  TaskExecutor ex(task(PrimitiveKind::PatrolLine, line), kStart, kParams);
  const auto flight = fly(ex, kStart, kParams, 3 * 3600);
  EXPECT_LT(flight.done_after, 0);
  // Both ends are visited again and again.
  int at_end = 0, at_start = 0;
  bool near_end = false, near_start = false;
  for (const Pose& p : flight.poses) {
    const bool e = (p.position - line[1]).norm() < 10, s = (p.position - line[0]).norm() < 10;
    if (e && !near_end) ++at_end;
    if (s && !near_start) ++at_start;
    near_end = e;
    near_start = s;
  }
  EXPECT_GT(at_end, 10);
  EXPECT_GT(at_start, 10);
}

TEST(Executor, PatrolAreaCirclesTheBoundaryForEver) {
  const std::vector<Vec2> area = {{0, 0}, {1500, 0}, {1500, 1000}, {0, 1000}};
  TaskExecutor ex(task(PrimitiveKind::PatrolArea, area), kStart, kParams);
  const auto flight = fly(ex, kStart, kParams, 3 * 3600);
  EXPECT_LT(flight.done_after, 0);
  for (const Vec2& corner : area) EXPECT_LE(distance_to_track(corner, flight.poses), 5);
  expect_limits_kept(flight);
}

TEST(Executor, ReplaceGeometryReplansFromTheCurrentPose) {
  TaskExecutor ex(task(PrimitiveKind::VisitPoint, {{3000, 0}}), kStart, kParams);
  auto flight = fly(ex, kStart, kParams, 60);
  EXPECT_LT(flight.done_after, 0);
  const Pose here = flight.poses.back();
  ex.replace_geometry(task(PrimitiveKind::VisitPoint, {{-2000, 1500}}), here);
  EXPECT_FALSE(ex.done());
  EXPECT_NEAR((ex.path().legs().front().start.position - here.position).norm(), 0, 1e-9);
  flight = fly(ex, here, kParams, 3600);
  ASSERT_GE(flight.done_after, 0);
  EXPECT_LE((flight.poses.back().position - Vec2(-2000, 1500)).norm(), kDefaultAcceptanceRadius + 1e-9);
}

}  // namespace
}  // namespace csl::sim
