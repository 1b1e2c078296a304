// Primitive well-formedness (docs/SEMANTICS.md sections 1 and 2).
#include "ir/primitive_check.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/ir/ast_builders.h"

namespace csl::ir {
namespace {
using namespace csl::testing;
using ::testing::HasSubstr;

std::string check(const ast::Primitive& p) {
  Diagnostics d;
  bool ok = check_primitive(p, "7", d);
  EXPECT_EQ(ok, !d.has_errors());
  return messages(d);
}

TEST(Primitive, ZeroDimensionHasExactlyOnePoint) {
  EXPECT_EQ(check(primitive(Behavior::Travel, 0, {{1, 1}})), "");
  EXPECT_THAT(check(primitive(Behavior::Travel, 0, {{1, 1}, {2, 2}})),
              HasSubstr("TRAVEL of mission '7': a visit point (DIMENSION 0) has exactly 1 POINT, not 2"));
  EXPECT_THAT(check(primitive(Behavior::Track, 0, {})), HasSubstr("loiter point (DIMENSION 0) has exactly 1 POINT, not 0"));
}

TEST(Primitive, OneDimensionNeedsTwoPoints) {
  EXPECT_EQ(check(primitive(Behavior::Track, 1, {{1, 1}, {2, 2}})), "");
  EXPECT_THAT(check(primitive(Behavior::Track, 1, {{1, 1}})),
              HasSubstr("a patrol line (DIMENSION 1) needs at least 2 POINTs, not 1"));
}

TEST(Primitive, TwoDimensionsNeedThreePoints) {
  EXPECT_THAT(check(primitive(Behavior::Travel, 2, {{1, 1}, {2, 2}})),
              HasSubstr("a sweep area (DIMENSION 2) needs at least 3 POINTs, not 2"));
}

TEST(Primitive, DimensionOutOfRangeIsError) {
  EXPECT_THAT(check(primitive(Behavior::Travel, 3, {{1, 1}})), HasSubstr("DIMENSION must be 0, 1 or 2, not 3"));
}

TEST(Primitive, LatitudeInRange) {
  EXPECT_THAT(check(primitive(Behavior::Travel, 0, {{90.5, 0}})),
              HasSubstr("POINT 1 has LAT 90.5; latitude must be in [-90, 90]"));
  EXPECT_EQ(check(primitive(Behavior::Travel, 0, {{-90, 0}})), "");
}

TEST(Primitive, LongitudeInRange) {
  EXPECT_THAT(check(primitive(Behavior::Travel, 1, {{0, 0}, {0, -181}})),
              HasSubstr("POINT 2 has LON -181; longitude must be in [-180, 180]"));
}

TEST(Primitive, SimplePolygonIsAccepted) { EXPECT_EQ(check(square()), ""); }

TEST(Primitive, SelfIntersectingPolygonIsError) {
  EXPECT_THAT(check(primitive(Behavior::Travel, 2, {{0, 0}, {1, 1}, {1, 0}, {0, 1}})),
              HasSubstr("the polygon is not simple: the edge from POINT 1 to POINT 2 meets the edge from POINT 3 to POINT 4"));
}

TEST(Primitive, RepeatedConsecutivePointsAreError) {
  EXPECT_THAT(check(primitive(Behavior::Track, 2, {{0, 0}, {0, 1}, {0, 1}, {1, 1}})),
              HasSubstr("POINT 3 repeats POINT 2"));
  EXPECT_THAT(check(primitive(Behavior::Track, 2, {{0, 0}, {0, 1}, {1, 1}, {0, 0}})),
              HasSubstr("the last POINT repeats the first"));
}

TEST(Primitive, CollinearPointsAreError) {
  EXPECT_THAT(check(primitive(Behavior::Travel, 2, {{0, 0}, {0, 1}, {0, 2}, {1, 1}})),
              HasSubstr("POINT 2 is collinear with its neighbours POINT 1 and POINT 3"));
}

TEST(Primitive, ZeroAreaPolygonIsError) {
  EXPECT_THAT(check(primitive(Behavior::Travel, 2, {{0, 0}, {0, 1}, {0, 2}})), HasSubstr("zero area"));
}

TEST(Primitive, RadiusAndWidthArePositive) {
  ast::Primitive p = primitive(Behavior::Track, 0, {{0, 0}});
  p.radius = 0;
  p.width = -5;
  std::string e = check(p);
  EXPECT_THAT(e, HasSubstr("RADIUS must be positive (metres), not 0"));
  EXPECT_THAT(e, HasSubstr("WIDTH must be positive (metres), not -5"));
}

TEST(Primitive, ReferenceMustBeInertial) {
  ast::Primitive p = visit_point();
  p.reference = "BODY";
  EXPECT_THAT(check(p), HasSubstr("REFERENCE must be INERTIAL, not 'BODY'"));
}

// The lane bound (ir::PrimitiveLimits): a sweep's lanes are its extent across its longest
// edge over WIDTH; past the limit it is refused, with the numbers, at the primitive.
TEST(Primitive, SweepAreaWithMoreLanesThanTheLimitIsRefused) {
  ast::Primitive wide = primitive(Behavior::Travel, 2, {{0, 0}, {0, 60}, {20, 60}, {20, 0}}, 4);
  wide.width = 1;
  Diagnostics d;
  EXPECT_FALSE(check_primitive(wide, "7", d));
  ASSERT_EQ(d.error_count(), 1u);
  EXPECT_EQ(d.all().front().location.line, 4u);
  EXPECT_THAT(messages(d), HasSubstr("TRAVEL of mission '7': a sweep area this wide at WIDTH 1 m "
                                     "takes 2223902 lanes, more than the limit of 1000"));
  wide.width = 0.2;  // what ended in std::bad_alloc
  EXPECT_THAT(check(wide), HasSubstr("more than the limit of 1000"));
  // Without WIDTH: 100 m lanes.
  wide.width.reset();
  EXPECT_THAT(check(wide), HasSubstr("at WIDTH 100 m takes 22240 lanes"));
}

TEST(Primitive, SweepAreaWithinTheLaneLimitIsAccepted) {
  // 0.01 degree (1.1 km) at 10 m: 112 lanes.
  ast::Primitive field = square(0.01);
  field.width = 10;
  EXPECT_EQ(check(field), "");
  EXPECT_NEAR(sweep_lane_count(field), 112, 1);
  // The limit is an option.
  Diagnostics d;
  EXPECT_FALSE(check_primitive(field, "7", d, ast::Syntax::Xml, PrimitiveLimits{100}));
  EXPECT_THAT(messages(d), HasSubstr("takes 112 lanes, more than the limit of 100"));
  // Patrol areas are not flown in lanes.
  ast::Primitive patrol = primitive(Behavior::Track, 2, {{0, 0}, {0, 60}, {20, 60}, {20, 0}});
  patrol.width = 1;
  EXPECT_EQ(check(patrol), "");
}

}  // namespace
}  // namespace csl::ir
