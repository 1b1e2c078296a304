#pragma once
// A mixed workload for the allocator at scale (docs/CCS.md, "A mixed workload"): the
// paper's terminating (travel) mission kinds, visit point, visit line and sweep area
// (Table I), in proportions given by a Mix, for T tasks x A vehicles (speed 20 m/s, turn
// radius 150 m) in a square whose side grows with sqrt(A / 10) from 10 km at 10 vehicles
// (the paper's 10 km square, and the same tasks and vehicles per km^2 at every size).
//   vehicle      position uniform in the square, heading uniform in [0, 2 pi);
//   visit point  uniform in the square;
//   visit line   a border: 3 points, the first uniform in the square, two legs of equal
//                length in a direction uniform in [0, 2 pi) and the second turned by an
//                angle uniform in [-30, 30] degrees, total length uniform in 300 m-2 km;
//   sweep area   a rectangle, centre uniform in the square, area uniform in 0.1-1 km^2,
//                aspect (long / short side) uniform in 1-3, rotation uniform in [0, pi),
//                at the default lane width (100 m, no WIDTH: ir::kDefaultSweepWidth).
// Lines and areas may reach past the square's edge. The kinds are given by counts, not
// drawn: the first round(T x points %) tasks are visit points, then the lines, then the
// areas (ids in that order). Draws: support/uniform.h from `seed` (mt19937_64, each
// uniform its top 53 bits mapped to [lo, hi), as the paper's experiment draws; no std
// distributions, whose output the standard leaves to the library), every value drawn into a named variable in the
// order written here, so every compiler builds the same workload.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "sim/ccs/problem.h"
#include "support/uniform.h"

namespace csl::bench {

// Percentages of visit points and visit lines; the rest are sweep areas.
struct Mix {
  int points = 100;
  int lines = 0;
};

inline double mixed_workload_side(int agents) { return 10000 * std::sqrt(agents / 10.0); }

inline ccs::Problem mixed_workload(int agents, int tasks, Mix mix, std::uint64_t seed) {
  using sim::Vec2;
  Uniform u(seed);
  const double side = mixed_workload_side(agents);
  std::vector<ccs::Agent> as;
  for (int i = 0; i < agents; ++i) {
    const double x = u.between(0, side);
    const double y = u.between(0, side);
    const double heading = u.between(0, 2 * std::numbers::pi);
    as.push_back(ccs::Agent{"a" + std::to_string(1000 + i), sim::Pose{Vec2(x, y), heading}, 20, 150});
  }
  const int points = static_cast<int>(std::lround(tasks * mix.points / 100.0));
  const int lines = static_cast<int>(std::lround(tasks * mix.lines / 100.0));
  std::vector<ccs::Task> ts;
  for (int i = 0; i < tasks; ++i) {
    sim::TaskGeometry g;
    if (i < points) {
      const double x = u.between(0, side);
      const double y = u.between(0, side);
      g.kind = ir::PrimitiveKind::VisitPoint;
      g.points = {Vec2(x, y)};
    } else if (i < points + lines) {
      const double x = u.between(0, side);
      const double y = u.between(0, side);
      const double direction = u.between(0, 2 * std::numbers::pi);
      const double bend = u.between(-std::numbers::pi / 6, std::numbers::pi / 6);
      const double length = u.between(300, 2000);
      const Vec2 first(x, y);
      const Vec2 middle = first + length / 2 * Vec2(std::cos(direction), std::sin(direction));
      const Vec2 last =
          middle + length / 2 * Vec2(std::cos(direction + bend), std::sin(direction + bend));
      g.kind = ir::PrimitiveKind::VisitLine;
      g.points = {first, middle, last};
    } else {
      const double x = u.between(0, side);
      const double y = u.between(0, side);
      const double area = u.between(0.1e6, 1e6);
      const double aspect = u.between(1, 3);
      const double rotation = u.between(0, std::numbers::pi);
      const double short_side = std::sqrt(area / aspect), long_side = short_side * aspect;
      const Vec2 along(std::cos(rotation), std::sin(rotation)), across(-along.y(), along.x());
      const Vec2 corner = Vec2(x, y) - long_side / 2 * along - short_side / 2 * across;
      g.kind = ir::PrimitiveKind::SweepArea;
      g.points = {corner, corner + long_side * along, corner + long_side * along + short_side * across,
                  corner + short_side * across};
    }
    ts.push_back(ccs::Task{"t" + std::to_string(10000 + i), std::move(g)});
  }
  return ccs::make_problem(std::move(as), std::move(ts));
}

}  // namespace csl::bench
