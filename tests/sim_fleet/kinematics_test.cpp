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

TEST(Kinematics, ClampTurnRate) {
  const VehicleParams p;
  EXPECT_DOUBLE_EQ(clamp_turn_rate(5, p), 0.2);
  EXPECT_DOUBLE_EQ(clamp_turn_rate(-5, p), -0.2);
  EXPECT_DOUBLE_EQ(clamp_turn_rate(0.1, p), 0.1);
}

// Whatever the target, the command respects the limit and one step moves exactly
// speed * dt along an arc (so the chord is at most that, and close to it).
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
  RC_ASSERT(chord <= params.speed * kIntegrationStep + 1e-9);
  RC_ASSERT(chord >= params.speed * kIntegrationStep * 0.999);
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
