#include "sim/geometry/pose.h"

#include <gtest/gtest.h>

#include <numbers>

namespace csl::sim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Pose, NormalizeAngleIntoRange) {
  EXPECT_DOUBLE_EQ(normalize_angle(0), 0);
  EXPECT_DOUBLE_EQ(normalize_angle(-kPi / 2), 3 * kPi / 2);
  EXPECT_DOUBLE_EQ(normalize_angle(5 * kPi), kPi);
  EXPECT_EQ(normalize_angle(-1e-18), 0);  // would round to 2*pi
  EXPECT_LT(normalize_angle(2 * kPi), 2 * kPi);
}

TEST(Pose, YawIsDegreesClockwiseFromNorth) {
  EXPECT_NEAR(heading_from_yaw_degrees(0), kPi / 2, 1e-12);        // north
  EXPECT_NEAR(heading_from_yaw_degrees(90), 0, 1e-12);             // east
  EXPECT_NEAR(heading_from_yaw_degrees(180), 3 * kPi / 2, 1e-12);  // south
  EXPECT_NEAR(heading_from_yaw_degrees(270), kPi, 1e-12);          // west
  EXPECT_NEAR(yaw_degrees_from_heading(0), 90, 1e-12);
  EXPECT_NEAR(yaw_degrees_from_heading(kPi / 2), 0, 1e-12);
  EXPECT_NEAR(yaw_degrees_from_heading(kPi), 270, 1e-12);
}

TEST(Pose, YawRoundTrip) {
  for (double yaw = 0; yaw < 360; yaw += 7.25) {
    EXPECT_NEAR(yaw_degrees_from_heading(heading_from_yaw_degrees(yaw)), yaw, 1e-9);
  }
}

}  // namespace
}  // namespace csl::sim
