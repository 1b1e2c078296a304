#include "sim/geometry/dubins.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>

#include "dubins_reference.h"

namespace csl::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr std::array<DubinsWord, 6> kWords = {DubinsWord::LSL, DubinsWord::RSR, DubinsWord::LSR,
                                              DubinsWord::RSL, DubinsWord::RLR, DubinsWord::LRL};

Pose pose(double x, double y, double heading) { return {Vec2(x, y), heading}; }

double heading_gap(double a, double b) {
  const double d = std::abs(normalize_angle(a) - normalize_angle(b));
  return std::min(d, 2 * kPi - d);
}

void expect_reaches(const DubinsPath& path, const Pose& goal, double tolerance = 1e-8) {
  const Pose end = path.sample(path.length());
  EXPECT_NEAR((end.position - goal.position).norm(), 0, tolerance * path.radius);
  EXPECT_NEAR(heading_gap(end.heading, goal.heading), 0, tolerance);
}

std::vector<std::pair<Pose, Pose>> random_pairs(int count, double spread, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-spread, spread), angle(0, 2 * kPi);
  std::vector<std::pair<Pose, Pose>> pairs;
  for (int i = 0; i < count; ++i) {
    pairs.emplace_back(pose(coord(rng), coord(rng), angle(rng)),
                       pose(coord(rng), coord(rng), angle(rng)));
  }
  return pairs;
}

// The convention: headings CCW from +x, radius 1, the six words of Dubins (1957). From
// (0,0) heading 0 to (5,0) heading 3 rad the shortest word is RSL: a right turn of
// 0.422168 rad, 4.428184 straight, a left turn of 3.422168 rad; 8.272519 in all.
TEST(Dubins, KnownValueRsl) {
  const DubinsPath path = dubins_shortest(pose(0, 0, 0), pose(5, 0, 3), 1);
  EXPECT_EQ(path.word, DubinsWord::RSL);
  EXPECT_NEAR(path.length(), 8.272519, 1e-6);
  EXPECT_NEAR(path.lengths[0], 0.422168, 1e-6);
  EXPECT_NEAR(path.lengths[1], 4.428184, 1e-6);
  EXPECT_NEAR(path.lengths[2], 3.422168, 1e-6);
  EXPECT_NEAR(dubins_length(pose(0, 0, 0), pose(5, 0, 3), 1), path.length(), 1e-12);
  // Scaling: radius 100 m and 500 m apart is 100 times longer.
  EXPECT_NEAR(dubins_length(pose(0, 0, 0), pose(500, 0, 3), 100), 827.2519, 1e-3);
}

TEST(Dubins, KnownValuesSimple) {
  EXPECT_NEAR(dubins_length(pose(0, 0, 0), pose(10, 0, 0), 1), 10, 1e-12);
  // A half circle to the left: (0,0) east to (0,2) west.
  EXPECT_NEAR(dubins_length(pose(0, 0, 0), pose(0, 2, kPi), 1), kPi, 1e-12);
  // Quarter turn then straight: LSL.
  EXPECT_NEAR(dubins_length(pose(0, 0, 0), pose(1, 5, kPi / 2), 1), kPi / 2 + 4, 1e-12);
  // Same pose: nothing to fly.
  EXPECT_NEAR(dubins_length(pose(3, 4, 1), pose(3, 4, 1), 1), 0, 1e-9);
  // Same point, reversed heading, radius 1: the classic LRL/RLR bulb, 2*pi*(5/6)+...;
  // checked against the geometric reference.
  EXPECT_NEAR(dubins_length(pose(0, 0, 0), pose(0, 0, kPi), 1),
              testing::reference_dubins_length(pose(0, 0, 0), pose(0, 0, kPi), 1), 1e-9);
}

TEST(Dubins, EveryWordReachesTheGoal) {
  int solved = 0;
  for (const auto& [from, to] : random_pairs(2000, 6, 1)) {
    for (DubinsWord word : kWords) {
      const auto path = dubins_word(from, to, 1.3, word);
      if (!path) continue;
      ++solved;
      expect_reaches(*path, to);
      for (double l : path->lengths) EXPECT_GE(l, 0);
    }
  }
  EXPECT_GT(solved, 8000);  // most words exist for most pairs
}

TEST(Dubins, ShortestIsTheLeastWordAndMatchesTheGeometricReference) {
  for (const auto& [from, to] : random_pairs(5000, 8, 2)) {
    const DubinsPath best = dubins_shortest(from, to, 1);
    for (DubinsWord word : kWords) {
      if (auto path = dubins_word(from, to, 1, word)) {
        EXPECT_GE(path->length(), best.length() - 1e-12);
      }
    }
    expect_reaches(best, to);
    EXPECT_NEAR(best.length(), testing::reference_dubins_length(from, to, 1), 1e-8);
    EXPECT_NEAR(dubins_length(from, to, 1), best.length(), 1e-9);
  }
}

TEST(Dubins, CloseConfigurationsUseThreeArcWords) {
  int three_arc = 0;
  for (const auto& [from, to] : random_pairs(3000, 1.5, 3)) {
    const DubinsPath best = dubins_shortest(from, to, 1);
    if (best.word == DubinsWord::RLR || best.word == DubinsWord::LRL) ++three_arc;
    EXPECT_NEAR(best.length(), testing::reference_dubins_length(from, to, 1), 1e-8);
    EXPECT_NEAR(dubins_length(from, to, 1), best.length(), 1e-9);
  }
  EXPECT_GT(three_arc, 100);
}

TEST(Dubins, SampledPathIsContinuousAndNeverTurnsTighterThanTheRadius) {
  const double r = 2.5, step = 0.01;
  for (const auto& [from, to] : random_pairs(200, 10, 4)) {
    const DubinsPath path = dubins_shortest(from, to, r);
    EXPECT_NEAR((path.sample(0).position - from.position).norm(), 0, 1e-12);
    Pose previous = path.sample(0);
    for (double s = step; s <= path.length(); s += step) {
      const Pose here = path.sample(s);
      // Unit speed: consecutive samples are `step` apart (a chord, never longer).
      EXPECT_LE((here.position - previous.position).norm(), step + 1e-9);
      EXPECT_GE((here.position - previous.position).norm(), step * (1 - 1e-4));
      // Curvature: heading change per metre at most 1/r.
      EXPECT_LE(heading_gap(here.heading, previous.heading), step / r + 1e-9);
      previous = here;
    }
    expect_reaches(path, to);
  }
}

TEST(Dubins, SampleClampsToThePath) {
  const DubinsPath path = dubins_shortest(pose(0, 0, 0), pose(5, 0, 3), 1);
  EXPECT_NEAR((path.sample(-3).position - Vec2(0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((path.sample(1e9).position - Vec2(5, 0)).norm(), 0, 1e-9);
}

// Symmetries of the problem: rigid motions, mirroring, and reversal (flying the path
// backwards from the goal with reversed headings).
RC_GTEST_PROP(DubinsProperty, InvariantUnderRigidMotionMirrorAndReversal, ()) {
  const auto coord = [] { return *rc::gen::inRange(-4000, 4000) / 400.0; };
  const auto angle = [] { return *rc::gen::inRange(0, 6283) / 1000.0; };
  const Pose a = pose(coord(), coord(), angle());
  const Pose b = pose(coord(), coord(), angle());
  const double r = *rc::gen::inRange(1, 50) / 10.0;
  const double length = dubins_length(a, b, r);
  const double tolerance = 1e-7 * (1 + length);
  // Rotation by phi about the origin and a shift.
  const double phi = angle();
  const Eigen::Rotation2Dd rot(phi);
  const Vec2 shift(coord(), coord());
  const Pose ra{rot * a.position + shift, a.heading + phi}, rb{rot * b.position + shift, b.heading + phi};
  RC_ASSERT(std::abs(dubins_length(ra, rb, r) - length) < tolerance);
  // Mirror in the x axis.
  const Pose ma = pose(a.position.x(), -a.position.y(), -a.heading);
  const Pose mb = pose(b.position.x(), -b.position.y(), -b.heading);
  RC_ASSERT(std::abs(dubins_length(ma, mb, r) - length) < tolerance);
  // Reversal.
  const Pose rev_a{b.position, b.heading + kPi}, rev_b{a.position, a.heading + kPi};
  RC_ASSERT(std::abs(dubins_length(rev_a, rev_b, r) - length) < tolerance);
  // Never shorter than the straight line.
  RC_ASSERT(length >= (b.position - a.position).norm() - 1e-9);
}

}  // namespace
}  // namespace csl::sim

namespace csl::sim {
namespace {

// The allocator's form: poses prepared once. Same lengths as from plain poses, for any
// heading representation (negative, several turns, large).
TEST(Dubins, PreparedPosesGiveTheSameLengths) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> turns(-3, 3);
  for (const auto& [from, to] : random_pairs(3000, 6, 12)) {
    const double expected = dubins_length(from, to, 1);
    EXPECT_NEAR(dubins_length(PreparedPose(from), PreparedPose(to), 1), expected, 1e-12);
    const Pose from_turned{from.position, from.heading + 2 * kPi * turns(rng)};
    const Pose to_turned{to.position, to.heading + 2 * kPi * turns(rng)};
    EXPECT_NEAR(dubins_length(PreparedPose(from_turned), PreparedPose(to_turned), 1), expected, 1e-9);
  }
  const Pose far_heading{Vec2(0, 0), 1e5};
  EXPECT_NEAR(dubins_length(PreparedPose(far_heading), PreparedPose(pose(3, 1, 2)), 1),
              testing::reference_dubins_length(far_heading, pose(3, 1, 2), 1), 1e-8);
}

// Configurations on the boundaries between words: coincident positions, circles that
// just touch (the crossing words appear at centre distance 2, the three-arc words
// disappear at 4), goals straight ahead and behind.
TEST(Dubins, BoundaryConfigurationsMatchTheReference) {
  std::vector<std::pair<Pose, Pose>> cases;
  for (int i = 0; i < 16; ++i) {
    const double h = 2 * kPi * i / 16;
    cases.emplace_back(pose(0, 0, 0), pose(0, 0, h));       // same place
    cases.emplace_back(pose(0, 0, 0), pose(4, 0, h));       // left circles 4 apart when h = 0
    cases.emplace_back(pose(0, 0, 0), pose(0, 2, h));       // centres coincide when h = pi
    cases.emplace_back(pose(0, 0, h), pose(-3, 0, h));      // behind
    cases.emplace_back(pose(0, 0, 0), pose(2, 0, kPi + h)); // crossing circles touching
  }
  for (const auto& [from, to] : cases) {
    const double reference = testing::reference_dubins_length(from, to, 1);
    EXPECT_NEAR(dubins_length(from, to, 1), reference, 1e-8)
        << from.heading << " -> (" << to.position.transpose() << ") " << to.heading;
    EXPECT_NEAR(dubins_shortest(from, to, 1).length(), reference, 1e-8);
  }
}

}  // namespace
}  // namespace csl::sim
