#include "sim/geometry/local_frame.h"

#include <gtest/gtest.h>

namespace csl::sim {
namespace {

// Camp Roberts, CA (the paper's test site).
constexpr double kLat0 = 35.7167, kLon0 = -120.7636;

TEST(LocalFrame, OriginIsZero) {
  const LocalFrame frame(kLat0, kLon0, 250);
  const Vec2 p = frame.to_local(kLat0, kLon0);
  EXPECT_NEAR(p.x(), 0, 1e-9);
  EXPECT_NEAR(p.y(), 0, 1e-9);
  EXPECT_DOUBLE_EQ(frame.origin().alt, 250);
}

TEST(LocalFrame, AxesAreEastAndNorth) {
  const LocalFrame frame(kLat0, kLon0);
  const Vec2 north = frame.to_local(kLat0 + 0.01, kLon0);
  const Vec2 east = frame.to_local(kLat0, kLon0 + 0.01);
  EXPECT_NEAR(north.x(), 0, 0.5);
  EXPECT_NEAR(north.y(), 1109.6, 1.0);  // ~111 km per degree of latitude
  EXPECT_GT(east.x(), 900);
  EXPECT_NEAR(east.y(), 0, 1.0);
}

TEST(LocalFrame, RoundTripToANanodegree) {
  const LocalFrame frame(kLat0, kLon0, 120);
  for (double dlat = -0.5; dlat <= 0.5; dlat += 0.125) {
    for (double dlon = -0.5; dlon <= 0.5; dlon += 0.125) {
      const Vec2 local = frame.to_local(kLat0 + dlat, kLon0 + dlon);
      const GeoPosition geo = frame.to_geo(local, 80);
      EXPECT_NEAR(geo.lat, kLat0 + dlat, 1e-9);
      EXPECT_NEAR(geo.lon, kLon0 + dlon, 1e-9);
      EXPECT_DOUBLE_EQ(geo.alt, 80);
      const Vec2 again = frame.to_local(geo.lat, geo.lon);
      EXPECT_NEAR((again - local).norm(), 0, 1e-6);
    }
  }
}

TEST(LocalFrame, CopiesAndMovesAreIndependent) {
  LocalFrame a(kLat0, kLon0);
  LocalFrame b = a;
  LocalFrame c(0, 0);
  c = b;
  LocalFrame d = std::move(b);
  EXPECT_DOUBLE_EQ(c.origin().lat, kLat0);
  EXPECT_DOUBLE_EQ(d.origin().lon, kLon0);
  EXPECT_NEAR(a.to_local(kLat0 + 0.001, kLon0).y(), d.to_local(kLat0 + 0.001, kLon0).y(), 1e-12);
}

}  // namespace
}  // namespace csl::sim

#include "sim/geometry/primitive_geometry.h"

namespace csl::sim {
namespace {

TEST(PrimitiveGeometry, PointsInTheLocalFrame) {
  const LocalFrame frame(kLat0, kLon0);
  ast::Primitive p;
  p.behavior = ir::Behavior::Travel;
  p.dimension = 2;
  p.width = 40;
  p.points = {{kLat0, kLon0, {}, {}}, {kLat0 + 0.01, kLon0, {}, {}}, {kLat0, kLon0 + 0.01, {}, {}}};
  const TaskGeometry g = task_geometry(p, frame);
  EXPECT_EQ(g.kind, ir::PrimitiveKind::SweepArea);
  EXPECT_EQ(g.width, 40);
  ASSERT_EQ(g.points.size(), 3u);
  EXPECT_NEAR(g.points[1].y(), 1109.6, 1.0);
  EXPECT_GT(g.points[2].x(), 900);
}

}  // namespace
}  // namespace csl::sim
