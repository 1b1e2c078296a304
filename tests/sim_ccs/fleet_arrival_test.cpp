// The arrival headings and least legs of DubinsCostModel's paths to a point
// (sim/ccs/fleet_arrival.h), against sampled shortest paths with free final heading.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "sim/ccs/fleet_arrival.h"
#include "sim/geometry/dubins.h"

namespace csl::ccs {
namespace {

constexpr double kPi = std::numbers::pi;

// The angle from a to b in (-pi, pi].
double offset(double a, double b) { return std::remainder(b - a, 2 * kPi); }

TEST(FleetArrival, EveryShortestPathLongerThanTwoRadiiTurnsThenArrivesAsAllowed) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int i = 0; i < 20000; ++i) {
    const double r = 50 + 200 * unit(rng);
    const double d = 2 * r * (1 + 1e-6) + 3000 * unit(rng) * unit(rng);
    const double chord = 2 * kPi * unit(rng), heading = 2 * kPi * unit(rng);
    const sim::Vec2 from(1000 * unit(rng), 1000 * unit(rng));
    const sim::Vec2 to = from + d * sim::Vec2(std::cos(chord), std::sin(chord));
    const sim::PointPath path = sim::dubins_to_point(sim::Pose{from, heading}, to, r);
    ASSERT_TRUE(path.path.word == sim::DubinsWord::LSL || path.path.word == sim::DubinsWord::RSR) << i;
    const double phi = offset(chord, heading), delta = offset(chord, path.end.heading);
    EXPECT_LT(std::abs(delta), std::asin(2 * r / d) + 1e-9) << i;
    EXPECT_TRUE(fleet_arrival_possible(phi, phi, delta, delta, d, r)) << i;
    // In ranges around them (shifted by whole turns: compared modulo 2 pi), and with a
    // larger radius.
    EXPECT_TRUE(fleet_arrival_possible(phi - 0.05 + 2 * kPi, phi + 0.01 + 2 * kPi,
                                       delta - 0.02 - 2 * kPi, delta + 0.03 - 2 * kPi, d, r)) << i;
    EXPECT_TRUE(fleet_arrival_possible(phi, phi, delta, delta, d, r * (1 + 1e-3))) << i;
  }
}

TEST(FleetArrival, RefusesArrivalsTheTurnCannotMake) {
  // 1 km at a 150 m radius: heading at the point, the path is straight.
  EXPECT_TRUE(fleet_arrival_possible(0, 0, 0, 0, 1000, 150));
  EXPECT_FALSE(fleet_arrival_possible(-0.01, 0.01, 0.2, 0.25, 1000, 150));
  // Whatever the departure, never beyond asin(2 r / d) = 0.305 of the chord...
  EXPECT_FALSE(fleet_arrival_possible(-kPi, kPi, 0.31, 0.4, 1000, 150));
  EXPECT_FALSE(fleet_arrival_possible(-kPi, kPi, kPi - 0.4, kPi + 0.4, 1000, 150));
  // ...but within it a heading turned away from the point can arrive there.
  EXPECT_TRUE(fleet_arrival_possible(kPi - 0.1, kPi + 0.1, 0.25, 0.3, 1000, 150));
  // Two radii or less: not limited.
  EXPECT_TRUE(fleet_arrival_possible(0, 0, 2, 2.1, 300, 150));
}

TEST(FleetLegLeast, IsTheShortestPathAtOneHeadingAndNeverAboveItOverARange) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int i = 0; i < 3000; ++i) {
    const double r = 50 + 200 * unit(rng);
    const double d = 2 * r * (1 + 1e-6) + 3000 * unit(rng) * unit(rng);
    const double phi = 2 * kPi * unit(rng) - kPi;
    const auto length = [&](double heading) {
      return sim::dubins_to_point(sim::Pose{sim::Vec2(0, 0), heading}, sim::Vec2(d, 0), r).length;
    };
    EXPECT_NEAR(fleet_leg_least(phi, phi, d, r), length(phi), 1e-6 * d) << i;
    const double low = phi - 0.1 * unit(rng), high = phi + 0.1 * unit(rng);
    const double least = fleet_leg_least(low, high, d, r);
    double sampled = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 50; ++k) sampled = std::min(sampled, length(low + (high - low) * k / 50));
    EXPECT_LE(least, sampled) << i;
    EXPECT_GE(least, sampled - 2 * r * (high - low) / 50 - 1e-6 * d) << i;  // the samples' spacing
    // With a smaller radius the least is no larger.
    EXPECT_LE(fleet_leg_least(low, high, d, r * 0.9), least + 1e-9 * d) << i;
  }
  EXPECT_NEAR(fleet_leg_least(-0.1, 0.1, 1000, 150), 1000, 1e-5);  // holds the chord
}

}  // namespace
}  // namespace csl::ccs
