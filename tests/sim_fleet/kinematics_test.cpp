#include "sim/fleet/kinematics.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/fleet/guidance.h"

namespace csl::sim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Kinematics, Defaults) {
  const VehicleParams p;
  EXPECT_EQ(p.speed, 20);
  EXPECT_EQ(p.turn_radius, 100);
  EXPECT_DOUBLE_EQ(p.max_turn_rate(), 0.2);
  EXPECT_EQ(kIntegrationStep, 0.1);
}

TEST(Kinematics, StraightAndExactArc) {
  const Pose straight = integrate_pose({Vec2(1, 2), kPi / 2}, 20, 0, 0.5);
  EXPECT_NEAR((straight.position - Vec2(1, 12)).norm(), 0, 1e-12);
  // A full circle at the maximum rate comes back to the start.
  Pose p{Vec2(0, 0), 0};
  const VehicleParams params;
  const double period = 2 * kPi / params.max_turn_rate();
  const int steps = static_cast<int>(std::lround(period / kIntegrationStep * 100));
  for (int i = 0; i < steps; ++i) p = integrate_pose(p, params.speed, params.max_turn_rate(), period / steps);
  EXPECT_NEAR(p.position.norm(), 0, 1e-6);
  // Quarter circle to the left: centre (0, 100).
  const Pose q = integrate_pose({Vec2(0, 0), 0}, 20, 0.2, kPi / 2 / 0.2);
  EXPECT_NEAR((q.position - Vec2(100, 100)).norm(), 0, 1e-9);
  EXPECT_NEAR(q.heading, kPi / 2, 1e-12);
}

// The case the property once failed on (a fast vehicle on a tight circle): the step is
// an exact arc, and its chord is more than 0.1 % shorter than speed * dt.
TEST(Kinematics, AFastTightTurnIsAnExactArcWhoseChordIsShorterThanSpeedTimesStep) {
  VehicleParams p;
  p.speed = 55;
  p.turn_radius = 30;
  const Pose next = integrate_pose({Vec2(0, 0), 0}, p.speed, p.max_turn_rate(), kIntegrationStep);
  const double turned = p.max_turn_rate() * kIntegrationStep;
  EXPECT_NEAR(next.position.norm(), 2 * p.turn_radius * std::sin(turned / 2), 1e-9);
  EXPECT_LT(next.position.norm(), 0.999 * p.speed * kIntegrationStep);
  EXPECT_NEAR(next.heading, turned, 1e-12);
}

TEST(Kinematics, ClampTurnRate) {
  const VehicleParams p;
  EXPECT_DOUBLE_EQ(clamp_turn_rate(5, p), 0.2);
  EXPECT_DOUBLE_EQ(clamp_turn_rate(-5, p), -0.2);
  EXPECT_DOUBLE_EQ(clamp_turn_rate(0.1, p), 0.1);
}

// Whatever the target, the command respects the limit and one step moves exactly
// speed * dt along an arc of the commanded rate: its chord is 2 (v / w) sin(w dt / 2),
// which for a tight turn at a high speed is well below speed * dt (55 m/s on a 30 m
// radius: 0.9986 of it).
RC_GTEST_PROP(KinematicsProperty, TurnRateLimitedAndSpeedConstant, ()) {
  VehicleParams params;
  params.speed = *rc::gen::inRange(5, 60);
  params.turn_radius = *rc::gen::inRange(30, 400);
  const Pose pose{Vec2(*rc::gen::inRange(-1000, 1000), *rc::gen::inRange(-1000, 1000)),
                  *rc::gen::inRange(0, 6283) / 1000.0};
  const Vec2 target(*rc::gen::inRange(-3000, 3000), *rc::gen::inRange(-3000, 3000));
  const double rate = pursuit_turn_rate(pose, target, params);
  RC_ASSERT(std::abs(rate) <= params.max_turn_rate() * (1 + 1e-12));
  const Pose next = integrate_pose(pose, params.speed, rate, kIntegrationStep);
  const double chord = (next.position - pose.position).norm();
  const double arc = params.speed * kIntegrationStep;
  const double turned = std::abs(rate) * kIntegrationStep;
  const double arc_chord = turned < 1e-9 ? arc : 2 * (arc / turned) * std::sin(turned / 2);
  RC_ASSERT(chord <= arc + 1e-9);
  RC_ASSERT(std::abs(chord - arc_chord) <= 1e-9 * arc);
}

TEST(Guidance, PursuitTurnsTowardsTheTarget) {
  const VehicleParams p;
  EXPECT_GT(pursuit_turn_rate({Vec2(0, 0), 0}, Vec2(100, 50), p), 0);   // left
  EXPECT_LT(pursuit_turn_rate({Vec2(0, 0), 0}, Vec2(100, -50), p), 0);  // right
  EXPECT_NEAR(pursuit_turn_rate({Vec2(0, 0), 0}, Vec2(100, 0), p), 0, 1e-12);
  EXPECT_DOUBLE_EQ(pursuit_turn_rate({Vec2(0, 0), 0}, Vec2(-100, 1), p), 0.2);  // behind
  // A point on the vehicle's left turning circle: exactly the maximum rate.
  EXPECT_NEAR(pursuit_turn_rate({Vec2(0, 0), 0}, Vec2(100 * std::sin(0.5), 100 * (1 - std::cos(0.5))), p),
              0.2, 1e-9);
}

}  // namespace
}  // namespace csl::sim
