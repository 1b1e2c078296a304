#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "sim/geometry/dubins.h"

namespace csl::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// Brute force: the least Dubins length over final headings, sampled finely.
double brute_force(const Pose& from, const Vec2& to, double r) {
  double best = std::numeric_limits<double>::infinity();
  constexpr int kSteps = 7200;
  for (int i = 0; i < kSteps; ++i) {
    best = std::min(best, dubins_length(from, {to, 2 * kPi * i / kSteps}, r));
  }
  return best;
}

void expect_valid(const Pose& from, const Vec2& to, double r, const PointPath& result) {
  EXPECT_NEAR((result.path.sample(result.length).position - to).norm(), 0, 1e-8 * r);
  EXPECT_NEAR((result.end.position - to).norm(), 0, 1e-8 * r);
  EXPECT_NEAR(result.path.length(), result.length, 1e-12);
  EXPECT_NEAR((result.path.start.position - from.position).norm(), 0, 1e-12);
  // The free-heading path is never longer than a path with a fixed heading.
  EXPECT_LE(result.length, dubins_length(from, {to, from.heading}, r) + 1e-9);
}

TEST(DubinsToPoint, StraightAhead) {
  const PointPath p = dubins_to_point({Vec2(0, 0), 0}, Vec2(10, 0), 1);
  EXPECT_NEAR(p.length, 10, 1e-12);
  EXPECT_NEAR(p.end.heading, 0, 1e-12);
}

TEST(DubinsToPoint, QuarterTurnOntoThePoint) {
  // (1, 1) is on the left turning circle: a quarter circle and nothing else.
  const PointPath p = dubins_to_point({Vec2(0, 0), 0}, Vec2(1, 1), 1);
  EXPECT_NEAR(p.length, kPi / 2, 1e-9);
  EXPECT_NEAR(p.end.heading, kPi / 2, 1e-9);
}

TEST(DubinsToPoint, PointInsideTheTurningCircle) {
  // (0, 0.5) is inside the left circle (centre (0,1), radius 1): turn right first and
  // come round; brute force agrees.
  const Pose from{Vec2(0, 0), 0};
  const Vec2 to(0, 0.5);
  const PointPath p = dubins_to_point(from, to, 1);
  expect_valid(from, to, 1, p);
  EXPECT_NEAR(p.length, brute_force(from, to, 1), 1e-4);
  EXPECT_GT(p.length, kPi);  // much longer than the distance
}

TEST(DubinsToPoint, MatchesBruteForceOverFinalHeadings) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-4, 4), angle(0, 2 * kPi);
  int inside = 0;
  for (int i = 0; i < 300; ++i) {
    const Pose from{Vec2(coord(rng), coord(rng)), angle(rng)};
    // Half the cases near the start, often inside a turning circle.
    const double spread = i % 2 == 0 ? 1.0 : 4.0;
    const Vec2 to = from.position + Vec2(coord(rng), coord(rng)) * spread / 4;
    const PointPath p = dubins_to_point(from, to, 1);
    expect_valid(from, to, 1, p);
    if (p.path.word == DubinsWord::RLR || p.path.word == DubinsWord::LRL) ++inside;
    const double brute = brute_force(from, to, 1);
    EXPECT_LE(p.length, brute + 1e-9) << i;
    EXPECT_NEAR(p.length, brute, 2e-3) << i;
  }
  EXPECT_GT(inside, 5);  // the two-turn case was exercised
}

}  // namespace
}  // namespace csl::sim

namespace csl::sim {
namespace {

// The end pose is the point itself with the heading the path arrives with, and the
// prepared form gives the same path.
TEST(DubinsToPoint, EndPoseIsWhereThePathArrives) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> coord(-3, 3), angle(-7, 7);
  for (int i = 0; i < 2000; ++i) {
    const Pose from{Vec2(coord(rng), coord(rng)), angle(rng)};
    const Vec2 to = from.position + Vec2(coord(rng), coord(rng));
    const PointPath p = dubins_to_point(from, to, 1);
    EXPECT_EQ(p.end.position, to);
    const double sampled = p.path.sample(p.length).heading;
    const double gap = std::abs(normalize_angle(sampled) - p.end.heading);
    EXPECT_LT(std::min(gap, 2 * kPi - gap), 1e-9) << i;
    const PointPath q = dubins_to_point(PreparedPose(from), to, 1);
    EXPECT_EQ(q.length, p.length);
    EXPECT_EQ(q.path.word, p.path.word);
  }
}

}  // namespace
}  // namespace csl::sim
