#include "sim/geometry/pose.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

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

// What normalize_angle computed before its fast paths (2026-12-17): the result for every
// angle, to the bit.
double normalize_by_fmod(double radians) {
  double a = std::fmod(radians, kTwoPi);
  if (a < 0) a += kTwoPi;
  if (a >= kTwoPi) a = 0;
  return a;
}

TEST(Pose, NormalizeAngleGivesFmodsResultToTheBitWithinAndBeyondATurn) {
  std::vector<double> angles = {0.0, -0.0, kTwoPi, -kTwoPi, kPi, -kPi, 1e-300, -1e-300,
                                -1e-18, 7 * kTwoPi, -7 * kTwoPi};
  for (const double edge : {kTwoPi, -kTwoPi, 0.0, 2 * kTwoPi, -2 * kTwoPi}) {
    angles.push_back(std::nextafter(edge, 1e9));
    angles.push_back(std::nextafter(edge, -1e9));
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> turns(-3 * kTwoPi, 3 * kTwoPi);
  for (int i = 0; i < 100'000; ++i) angles.push_back(turns(rng));
  for (const double angle : angles) {
    const double fast = normalize_angle(angle), slow = normalize_by_fmod(angle);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(fast), std::bit_cast<std::uint64_t>(slow)) << angle;
  }
  EXPECT_TRUE(std::isnan(normalize_angle(std::nan(""))));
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
