#include "sim/geometry/sweep_lanes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace csl::sim {
namespace {

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

bool inside(const std::vector<Vec2>& polygon, const Vec2& p) {
  bool in = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2 &a = polygon[i], &b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      in = !in;
    }
  }
  return in;
}

// Every point of the polygon is within width/2 of a lane, and lanes stay inside.
void expect_covers(const std::vector<Vec2>& polygon, double width) {
  const auto passes = sweep_passes(polygon, width);
  ASSERT_FALSE(passes.empty());
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const Vec2& v : polygon) {
    x0 = std::min(x0, v.x()); x1 = std::max(x1, v.x());
    y0 = std::min(y0, v.y()); y1 = std::max(y1, v.y());
  }
  for (double x = x0; x <= x1; x += (x1 - x0) / 60) {
    for (double y = y0; y <= y1; y += (y1 - y0) / 60) {
      const Vec2 p(x, y);
      if (!inside(polygon, p)) continue;
      double nearest = 1e300;
      for (const auto& pass : passes) {
        for (const Lane& lane : pass) nearest = std::min(nearest, segment_distance(p, lane.from, lane.to));
      }
      EXPECT_LE(nearest, width / 2 + 1e-9) << x << "," << y;
    }
  }
  // Lane ends are within half a spacing of the polygon (they overhang slanted edges).
  for (const auto& pass : passes) {
    for (const Lane& lane : pass) {
      for (const Vec2& end : {lane.from, lane.to}) {
        double gap = inside(polygon, end) ? 0 : 1e300;
        for (std::size_t i = 0; i < polygon.size(); ++i) {
          gap = std::min(gap, segment_distance(end, polygon[i], polygon[(i + 1) % polygon.size()]));
        }
        EXPECT_LE(gap, width / 2 + 1e-9);
      }
    }
  }
}

TEST(SweepLanes, RectangleLanesFollowTheLongestEdge) {
  const std::vector<Vec2> rect = {{0, 0}, {1000, 0}, {1000, 400}, {0, 400}};
  const auto passes = sweep_passes(rect, 100);
  ASSERT_EQ(passes.size(), 4u);
  for (std::size_t k = 0; k < passes.size(); ++k) {
    ASSERT_EQ(passes[k].size(), 1u);
    EXPECT_NEAR(passes[k][0].from.y(), 50 + 100.0 * static_cast<double>(k), 1e-9);
    EXPECT_NEAR(std::abs(passes[k][0].to.x() - passes[k][0].from.x()), 1000, 1e-9);
  }
  expect_covers(rect, 100);
}

TEST(SweepLanes, ConcavePolygonSplitsLanes) {
  // A U shape: lanes across the arms have two intervals.
  const std::vector<Vec2> u = {{0, 0}, {900, 0}, {900, 600}, {600, 600},
                               {600, 200}, {300, 200}, {300, 600}, {0, 600}};
  const auto passes = sweep_passes(u, 80);
  bool split = false;
  for (const auto& pass : passes) split = split || pass.size() == 2;
  EXPECT_TRUE(split);
  expect_covers(u, 80);
}

TEST(SweepLanes, RotatedAndIrregularPolygons) {
  expect_covers({{0, 0}, {700, 300}, {500, 800}, {-100, 500}}, 60);
  expect_covers({{0, 0}, {1000, 0}, {500, 50}, {300, 900}}, 75);  // concave arrow
  expect_covers({{0, 0}, {50, 0}, {25, 30}}, 200);                 // one lane
}

TEST(SweepLanes, DegenerateInput) {
  EXPECT_TRUE(sweep_passes({{0, 0}, {1, 1}}, 10).empty());
  EXPECT_TRUE(sweep_passes({{0, 0}, {1, 0}, {0, 1}}, 0).empty());
}

// The fleet never expands a sweep past the lane limit (ir::PrimitiveLimits), even for a
// primitive no checker saw: a 2,000 km wide area at WIDTH 0.2 m is cut into the limit's
// strips, wider than asked.
TEST(SweepLanes, NeverMoreStripsThanTheLaneLimit) {
  const std::vector<Vec2> huge{{0, 0}, {6.6e6, 0}, {6.6e6, 2.2e6}, {0, 2.2e6}};
  const auto passes = sweep_passes(huge, 0.2);
  EXPECT_EQ(passes.size(), ir::PrimitiveLimits{}.max_sweep_lanes);
  EXPECT_EQ(sweep_passes(huge, 0.2, 50).size(), 50u);
  // Within the limit, the width is kept: 10 lanes of a 1 km square at 100 m.
  EXPECT_EQ(sweep_passes({{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}}, 100).size(), 10u);
}

}  // namespace
}  // namespace csl::sim
