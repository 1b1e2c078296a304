// Dubins paths between poses of the kind hand-written missions give: positions on a
// 100 m grid, headings multiples of pi/4, radius 100 m. There many words are exact
// tangencies (a straight of length 0, an arc of exactly 2 pi, circles exactly 2 or 4
// radii apart) and rounding, which changes with compile flags, lands on either side of
// every existence test. This file is built twice (tests/sim_geometry/CMakeLists.txt):
// against the library as built, and with the Dubins kernels compiled into the test at
// -O3 -march=native (FMA contraction), so that both are checked against one reference.
//
// The reference is endpoint-verified: it builds every candidate path generously (both
// middle circles of the three-arc words, each arc near 0 or 2 pi both ways, tangents
// within 1e-6 of existing) and keeps only the candidates whose end pose, flown by its
// own integration of the segments, is the goal. Its length is the least kept.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "sim/geometry/dubins.h"

namespace csl::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadius = 100;
constexpr double kInf = std::numeric_limits<double>::infinity();

double wrap(double a) {
  a = std::fmod(a, 2 * kPi);
  return a < 0 ? a + 2 * kPi : a;
}
double heading_gap(double a, double b) {
  const double d = wrap(a - b);
  return std::min(d, 2 * kPi - d);
}

struct Segment {
  int side = 0;  // +1 left, -1 right, 0 straight
  double length = 0;  // metres
};

Pose fly(Pose p, const Segment& s, double r) {
  if (s.side == 0) {
    p.position += s.length * Vec2(std::cos(p.heading), std::sin(p.heading));
    return p;
  }
  const Vec2 centre = p.position + s.side * r * Vec2(-std::sin(p.heading), std::cos(p.heading));
  const double h2 = p.heading + s.side * s.length / r;
  p.position = centre - s.side * r * Vec2(-std::sin(h2), std::cos(h2));
  p.heading = h2;
  return p;
}

bool ends_at(const Pose& end, const Pose& goal, double r) {
  return (end.position - goal.position).norm() <= 1e-6 * r &&
         heading_gap(end.heading, goal.heading) <= 1e-6;
}

// An arc of `a` radians, or also 0 when it is within rounding of a full turn or of 0.
std::vector<double> arc_candidates(double a) {
  std::vector<double> out{wrap(a)};
  if (out[0] > 2 * kPi - 1e-6 || out[0] < 1e-6) out.push_back(0);
  return out;
}

// A turn, a straight of `straight` metres, a turn: kept in `best` if it ends at `to`.
void verify_csc(const Pose& from, const Pose& to, double r, int s1, int s3, double a1,
                double straight, double a3, double& best) {
  for (double t : arc_candidates(a1)) {
    for (double q : arc_candidates(a3)) {
      Pose end = from;
      for (const Segment& s : {Segment{s1, t * r}, Segment{0, straight}, Segment{s3, q * r}}) {
        end = fly(end, s, r);
      }
      if (ends_at(end, to, r)) best = std::min(best, t * r + straight + q * r);
    }
  }
}

Vec2 centre(const Pose& p, double r, int side) {
  return p.position + side * r * Vec2(-std::sin(p.heading), std::cos(p.heading));
}
double angle_of(const Vec2& v) { return std::atan2(v.y(), v.x()); }

double endpoint_verified_length(const Pose& from, const Pose& to, double r) {
  double best = kInf;
  for (int s1 : {1, -1}) {
    for (int s3 : {1, -1}) {  // CSC
      const Vec2 v = centre(to, r, s3) - centre(from, r, s1);
      const double dist = v.norm();
      double straight = 0, psi = 0;
      if (s1 == s3) {
        straight = dist;
        psi = dist > 1e-9 * r ? angle_of(v) : from.heading;
      } else {
        if (dist < 2 * r * (1 - 1e-6)) continue;
        straight = std::sqrt(std::max(0.0, dist * dist - 4 * r * r));
        psi = angle_of(v) + s1 * std::atan2(2 * r, straight);
      }
      verify_csc(from, to, r, s1, s3, s1 * (psi - from.heading), straight,
                 s3 * (to.heading - psi), best);
    }
    // CCC: outer circles on side s1, the middle one touching both.
    const Vec2 c1 = centre(from, r, s1), c2 = centre(to, r, s1);
    const Vec2 v = c2 - c1;
    const double dist = v.norm();
    if (dist > 4 * r * (1 + 1e-6)) continue;
    const Vec2 normal = dist > 0 ? Vec2(-v.y(), v.x()) / dist : Vec2(1, 0);
    const double h = std::sqrt(std::max(0.0, 4 * r * r - dist * dist / 4));
    for (double sign : {1.0, -1.0}) {
      const Vec2 c3 = (c1 + c2) / 2 + sign * h * normal;
      const double h_a = angle_of(c3 - c1) + s1 * kPi / 2;
      const double h_b = angle_of(c2 - c3) - s1 * kPi / 2;
      for (double mid : arc_candidates(-s1 * (h_b - h_a))) {  // the middle turn, the other way
        for (double t : arc_candidates(s1 * (h_a - from.heading))) {
          for (double q : arc_candidates(s1 * (to.heading - h_b))) {
            Pose end = from;
            for (const Segment& s : {Segment{s1, t * r}, Segment{-s1, mid * r}, Segment{s1, q * r}}) {
              end = fly(end, s, r);
            }
            if (ends_at(end, to, r)) best = std::min(best, (t + mid + q) * r);
          }
        }
      }
    }
  }
  return best;
}

std::string describe(const Pose& p) {
  return "(" + std::to_string(p.position.x()) + ", " + std::to_string(p.position.y()) + ", " +
         std::to_string(p.heading * 4 / kPi) + " pi/4)";
}

// Starts on a 5 x 5 grid, goals on a 9 x 9 grid, 100 m apart; 8 headings each: 129,600 pairs.
template <typename Check>
void for_each_lattice_pair(Check check) {
  std::vector<Pose> starts, goals;
  for (int k = 0; k < 8; ++k) {
    for (int x = -4; x <= 4; ++x) {
      for (int y = -4; y <= 4; ++y) {
        const Pose p{Vec2(100.0 * x, 100.0 * y), k * kPi / 4};
        goals.push_back(p);
        if (std::abs(x) <= 2 && std::abs(y) <= 2) starts.push_back(p);
      }
    }
  }
  for (const Pose& from : starts) {
    for (const Pose& to : goals) check(from, to);
  }
}

TEST(DubinsLattice, LengthIsTheEndpointVerifiedShortestOnGridPoses) {
  int wrong = 0;
  for_each_lattice_pair([&](const Pose& from, const Pose& to) {
    const double reference = endpoint_verified_length(from, to, kRadius);
    const double length = dubins_length(from, to, kRadius);
    if (std::abs(length - reference) > 1e-6 && ++wrong <= 5) {
      ADD_FAILURE() << describe(from) << " -> " << describe(to) << ": " << length
                    << " m, reference " << reference << " m";
    }
  });
  EXPECT_EQ(wrong, 0);
}

TEST(DubinsLattice, ShortestPathEndsAtTheGoalAndIsTheEndpointVerifiedShortest) {
  int wrong = 0;
  for_each_lattice_pair([&](const Pose& from, const Pose& to) {
    const double reference = endpoint_verified_length(from, to, kRadius);
    const DubinsPath path = dubins_shortest(from, to, kRadius);
    const bool reaches = ends_at(path.sample(path.length()), to, kRadius);
    if ((!reaches || std::abs(path.length() - reference) > 1e-6) && ++wrong <= 5) {
      ADD_FAILURE() << describe(from) << " -> " << describe(to) << ": " << path.length()
                    << " m (ends at the goal: " << reaches << "), reference " << reference
                    << " m";
    }
  });
  EXPECT_EQ(wrong, 0);
}

// With a free final heading the path reaches the point and is never longer than the
// path that arrives with any of the lattice's headings.
TEST(DubinsLattice, PathToAPointReachesItAndIsNoLongerThanAnyFixedHeading) {
  int wrong = 0;
  for_each_lattice_pair([&](const Pose& from, const Pose& to) {
    const PointPath p = dubins_to_point(from, to.position, kRadius);
    const Pose end = p.path.sample(p.path.length());
    const bool reaches = (end.position - to.position).norm() <= 1e-6 * kRadius &&
                         heading_gap(end.heading, p.end.heading) <= 1e-6;
    const double fixed = dubins_length(from, to, kRadius);
    if ((!reaches || p.length > fixed + 1e-6) && ++wrong <= 5) {
      ADD_FAILURE() << describe(from) << " -> point of " << describe(to) << ": " << p.length
                    << " m (reaches it: " << reaches << "), with that heading " << fixed << " m";
    }
  });
  EXPECT_EQ(wrong, 0);
}

// The cases the issue found, by name.
TEST(DubinsLattice, ZeroLengthStraightBetweenTangentCirclesIsAWord) {
  const Pose from{Vec2(-400, 200), 3 * kPi / 2}, to{Vec2(-200, 0), 3 * kPi / 2};
  EXPECT_NEAR(dubins_length(from, to, kRadius), 314.159265, 1e-5);
  EXPECT_NEAR(dubins_shortest(from, to, kRadius).length(), 314.159265, 1e-5);
}

TEST(DubinsLattice, QuarterTurnHasNoExtraFullTurn) {
  const Pose from{Vec2(100, 0), 3 * kPi / 2}, to{Vec2(200, -100), 0};
  EXPECT_NEAR(dubins_length(from, to, kRadius), 157.079633, 1e-5);
  EXPECT_NEAR(dubins_shortest(from, to, kRadius).length(), 157.079633, 1e-5);
}

TEST(DubinsLattice, IdenticalStartAndGoalIsAnEmptyPathAtEveryLatticeHeading) {
  for (int k = 0; k < 8; ++k) {
    const Pose p{Vec2(300, -200), k * kPi / 4};
    EXPECT_NEAR(dubins_length(p, p, kRadius), 0, 1e-6) << k << " pi/4";
    EXPECT_NEAR(dubins_shortest(p, p, kRadius).length(), 0, 1e-6) << k << " pi/4";
  }
}

}  // namespace
}  // namespace csl::sim
