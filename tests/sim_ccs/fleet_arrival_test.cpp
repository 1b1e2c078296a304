// The arrival headings and least legs of DubinsCostModel's paths to a point
// (sim/ccs/fleet_arrival.h), against sampled shortest paths with free final heading.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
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
    const double d = 2 * r * (1 + 1e-5) + 3000 * unit(rng) * unit(rng);
    const double chord = 2 * kPi * unit(rng), heading = 2 * kPi * unit(rng);
    const sim::Vec2 from(1000 * unit(rng), 1000 * unit(rng));
    const sim::Vec2 to = from + d * sim::Vec2(std::cos(chord), std::sin(chord));
    const sim::PointPath path = sim::dubins_to_point(sim::Pose{from, heading}, to, r);
    ASSERT_TRUE(path.path.word == sim::DubinsWord::LSL || path.path.word == sim::DubinsWord::RSR) << i;
    const double phi = offset(chord, heading), delta = offset(chord, path.end.heading);
    EXPECT_LT(std::abs(delta), std::asin(2 * r / d) + 1e-9) << i;
    EXPECT_TRUE(fleet_arrival_possible(phi, phi, delta, delta, d, r, r)) << i;
    // In ranges around them (shifted by whole turns: compared modulo 2 pi), and with a
    // larger radius.
    EXPECT_TRUE(fleet_arrival_possible(phi - 0.05 + 2 * kPi, phi + 0.01 + 2 * kPi,
                                       delta - 0.02 - 2 * kPi, delta + 0.03 - 2 * kPi, d, r, r)) << i;
    EXPECT_TRUE(fleet_arrival_possible(phi, phi, delta, delta, d, r * 0.8, r * (1 + 1e-3))) << i;
  }
}

TEST(FleetArrival, RefusesArrivalsTheTurnCannotMake) {
  // 1 km at a 150 m radius: heading at the point, the path is straight.
  EXPECT_TRUE(fleet_arrival_possible(0, 0, 0, 0, 1000, 150, 150));
  EXPECT_FALSE(fleet_arrival_possible(-0.01, 0.01, 0.2, 0.25, 1000, 150, 150));
  // Whatever the departure, never beyond asin(2 r / d) = 0.305 of the chord...
  EXPECT_FALSE(fleet_arrival_possible(-kPi, kPi, 0.31, 0.4, 1000, 50, 150));
  EXPECT_FALSE(fleet_arrival_possible(-kPi, kPi, kPi - 0.4, kPi + 0.4, 1000, 50, 150));
  // ...but within it a heading turned away from the point can arrive there.
  EXPECT_TRUE(fleet_arrival_possible(kPi - 0.1, kPi + 0.1, 0.25, 0.3, 1000, 150, 150));
  // Two radii or less: where the point is inside a turning circle of some departure
  // heading (pi / 2 off the chord, 200 m at 150 m: the centre is 250 m away on one side,
  // 50 m on the other) the path may be two turns, still limited...
  EXPECT_FALSE(fleet_departure_turns_then_straight(kPi / 2 - 0.05, kPi / 2 + 0.05, 200, 150));
  const sim::PointPath side = sim::dubins_to_point(sim::Pose{sim::Vec2(0, 0), kPi / 2}, sim::Vec2(200, 0), 150);
  EXPECT_TRUE(side.path.word == sim::DubinsWord::LRL || side.path.word == sim::DubinsWord::RLR);
  const double turned = offset(0, side.end.heading);
  EXPECT_TRUE(fleet_arrival_possible(kPi / 2 - 0.05, kPi / 2 + 0.05, turned - 0.05, turned + 0.05, 200, 150, 150));
  EXPECT_FALSE(fleet_arrival_possible(kPi / 2 - 0.05, kPi / 2 + 0.05, turned + kPi / 2 - 0.05, turned + kPi / 2 + 0.05,
                                      200, 150, 150));
  // ...but limited near the chord (|sin phi| < 200 / 300; heading at the point, straight)...
  EXPECT_FALSE(fleet_arrival_possible(0, 0, 2, 2.1, 300, 150, 150));
  EXPECT_TRUE(fleet_departure_turns_then_straight(-0.05, 0.05, 200, 150));
  EXPECT_TRUE(fleet_arrival_possible(-0.05, 0.05, -0.05, 0.05, 200, 150, 150));
  EXPECT_FALSE(fleet_arrival_possible(-0.05, 0.05, 0.5, 0.6, 200, 150, 150));
  EXPECT_FALSE(fleet_arrival_possible(-0.05, 0.05, kPi - 0.1, kPi + 0.1, 200, 150, 150));
  // ...and near its reverse, where the turn is more than a half circle: at pi the path
  // turns 1.4 pi to arrive 0.4 pi to the side (as flown below), not along the chord.
  const sim::PointPath back = sim::dubins_to_point(sim::Pose{sim::Vec2(0, 0), kPi}, sim::Vec2(200, 0), 150);
  const double arrival = offset(0, back.end.heading);
  EXPECT_GT(std::abs(arrival), 0.5);
  EXPECT_TRUE(fleet_arrival_possible(kPi - 0.05, kPi + 0.05, arrival - 0.05, arrival + 0.05, 200, 150, 150));
  EXPECT_FALSE(fleet_arrival_possible(kPi - 0.05, kPi + 0.05, -0.05, 0.05, 200, 150, 150));
  EXPECT_FALSE(fleet_arrival_possible(kPi - 0.05, kPi + 0.05, kPi - 0.05, kPi + 0.05, 200, 150, 150));
}

// The bins the bound uses on a leg of d <= 2 R, R the fleet's largest radius: every
// sampled shortest path, with any radius of the fleet's, arrives in a bin the limit allows
// from its departure bin, and where that bin keeps the point outside both turning circles
// it is a turn then a straight.
TEST(FleetArrival, EveryShortestPathOfAtMostTwoRadiiArrivesAsAllowed) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  constexpr double kBin = 2 * kPi / 64;
  int straight = 0, refused = 0, two_turns_refused = 0;
  for (int i = 0; i < 40000; ++i) {
    const double least = 50 + 200 * unit(rng), largest = least * (1 + (i % 2) * unit(rng));
    const double r = least + (largest - least) * unit(rng);
    const double d = 2 * largest * unit(rng);
    // Half the headings near the chord or its reverse (where the limit applies).
    const double beta = std::asin(std::min(1.0, d / (2 * largest)));
    const double phi = i % 4 < 2 ? 2 * kPi * unit(rng) : (i % 4 == 2 ? 0 : kPi) + (2 * unit(rng) - 1) * beta;
    const double chord = 2 * kPi * unit(rng);
    const sim::Vec2 from(1000 * unit(rng), 1000 * unit(rng));
    const sim::Vec2 to = from + d * sim::Vec2(std::cos(chord), std::sin(chord));
    const sim::PointPath path = sim::dubins_to_point(sim::Pose{from, chord + phi}, to, r);
    const double delta = offset(chord, path.end.heading);
    // The bins holding the two headings (offsets from the chord), widened as the bound does.
    const double dep_low = phi - kBin * unit(rng), arr_low = delta - kBin * unit(rng);
    const double dep_high = dep_low + kBin + 2e-9, arr_high = arr_low + kBin + 2e-9;
    EXPECT_TRUE(fleet_arrival_possible(dep_low - 1e-9, dep_high, arr_low - 1e-9, arr_high, d, least, largest)) << i;
    EXPECT_TRUE(fleet_arrival_possible(phi, phi, delta, delta, d, r, r)) << i;
    // A bin a quarter turn away is refused now and then (the limit limits).
    const bool refuses =
        !fleet_arrival_possible(dep_low, dep_high, arr_low + kPi / 2, arr_high + kPi / 2, d, least, largest);
    if (!fleet_departure_turns_then_straight(dep_low - 1e-9, dep_high, d, largest)) {
      two_turns_refused += refuses;  // the path may be two turns
      continue;
    }
    ++straight;
    ASSERT_TRUE(path.path.word == sim::DubinsWord::LSL || path.path.word == sim::DubinsWord::RSR) << i;
    refused += refuses;
  }
  EXPECT_GT(straight, 10000);
  EXPECT_GT(refused, straight / 4);
  EXPECT_GT(two_turns_refused, 1000);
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

TEST(FleetLegLeast, OnLegsOfAtMostTwoRadiiIsTheShortestPathWhereThePointIsOutsideBothCircles) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(0, 1);
  int exact = 0;
  for (int i = 0; i < 6000; ++i) {
    const double r = 50 + 200 * unit(rng);
    const double d = 2 * r * unit(rng);
    const double beta = std::asin(d / (2 * r));
    const double phi = (i % 3 == 0 ? 2 * kPi * unit(rng) : (i % 3 == 1 ? 0 : kPi) + (2 * unit(rng) - 1) * beta);
    const auto length = [&](double heading) {
      return sim::dubins_to_point(sim::Pose{sim::Vec2(0, 0), heading}, sim::Vec2(d, 0), r).length;
    };
    const double at = fleet_leg_least(phi, phi, d, r);
    EXPECT_LE(at, length(phi)) << i;
    if (fleet_departure_turns_then_straight(phi, phi, d, r) && std::abs(offset(0, phi)) > 1e-6) {
      ++exact;
      EXPECT_NEAR(at, length(phi), 1e-6 * d + 1e-8 * length(phi)) << i;
    } else {
      EXPECT_NEAR(at, d, 1e-6 * d + 1e-9) << i;  // not priced: the straight line
    }
    const double low = phi - 0.1 * unit(rng), high = phi + 0.1 * unit(rng);
    const double least = fleet_leg_least(low, high, d, r);
    double sampled = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 50; ++k) sampled = std::min(sampled, length(low + (high - low) * k / 50));
    EXPECT_LE(least, sampled) << i;
    EXPECT_LE(fleet_leg_least(low, high, d, r * 0.9), sampled) << i;  // a smaller radius
  }
  EXPECT_GT(exact, 2000);
}

}  // namespace
}  // namespace csl::ccs
