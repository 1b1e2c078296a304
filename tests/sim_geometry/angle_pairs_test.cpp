// The paired inverse trigonometry (SLEEF's SIMD functions on x86-64) agrees with the C
// library to a few units in the last place, including the cases the Dubins kernels hit
// on purpose: zero vectors, the negative x axis, acos at +-1.
#include "sim/geometry/angle_pairs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace csl::sim::angle_pairs {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(AnglePairs, Atan2MatchesTheCLibrary) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int i = 0; i < 100000; ++i) {
    const Pair y{u(rng), u(rng)}, x{u(rng), u(rng)};
    const Pair r = atan2(y, x);
    EXPECT_NEAR(r.first, std::atan2(y.first, x.first), 1e-15);
    EXPECT_NEAR(r.second, std::atan2(y.second, x.second), 1e-15);
  }
  EXPECT_EQ(atan2({0, 0}, {0, 1}).first, 0.0);
  EXPECT_EQ(atan2({0, 0}, {0, 1}).second, 0.0);
  EXPECT_NEAR(atan2({0, 1}, {-1, 0}).first, kPi, 1e-15);
  EXPECT_NEAR(atan2({0, 1}, {-1, 0}).second, kPi / 2, 1e-15);
  EXPECT_NEAR(atan2({-1e-300, 0}, {-1, -1}).first, -kPi, 1e-15);
}

TEST(AnglePairs, AcosMatchesTheCLibrary) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 100000; ++i) {
    const Pair x{u(rng), u(rng)};
    const Pair r = acos(x);
    EXPECT_NEAR(r.first, std::acos(x.first), 1e-15);
    EXPECT_NEAR(r.second, std::acos(x.second), 1e-15);
  }
  EXPECT_EQ(acos({1, -1}).first, 0.0);
  EXPECT_NEAR(acos({1, -1}).second, kPi, 1e-15);
}

TEST(AnglePairs, SincosMatchesTheCLibrary) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-100, 100);
  for (int i = 0; i < 100000; ++i) {
    const Pair x{u(rng), u(rng)};
    Pair s, c;
    sincos(x, s, c);
    EXPECT_NEAR(s.first, std::sin(x.first), 1e-15);
    EXPECT_NEAR(c.second, std::cos(x.second), 1e-15);
  }
  Pair s, c;
  sincos({1e5, -3e7}, s, c);
  EXPECT_NEAR(s.first, std::sin(1e5), 1e-14);
  EXPECT_NEAR(c.second, std::cos(-3e7), 1e-14);
}

}  // namespace
}  // namespace csl::sim::angle_pairs
