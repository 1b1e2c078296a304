#pragma once
// The CCS benchmarks' instances (ccs_bench.cpp, ccs_bound_bench.cpp): vehicles and visit
// points drawn uniformly in a square.
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "sim/ccs/problem.h"

namespace csl::bench {

// `side`: of the square the starts and the points are drawn in (metres). Named draws, y
// then x: the order GCC evaluated the Vec2(coord(rng), coord(rng)) these instances were
// first drawn with (the arguments of one call are evaluated in an unspecified order), so
// the recorded figures stand and another compiler draws the same instances (with
// libstdc++'s uniform_real_distribution: another standard library may still draw others).
inline ccs::Problem random_problem(int agents, int tasks, unsigned seed, double side = 10000) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0, side);
  std::uniform_real_distribution<double> angle(0, 6.283185307179586);
  std::vector<ccs::Agent> as;
  for (int i = 0; i < agents; ++i) {
    const double y = coord(rng);
    const double x = coord(rng);
    const double heading = angle(rng);
    as.push_back(
        ccs::Agent{"a" + std::to_string(1000 + i), sim::Pose{sim::Vec2(x, y), heading}, 20, 150});
  }
  std::vector<ccs::Task> ts;
  for (int i = 0; i < tasks; ++i) {
    const double y = coord(rng);
    const double x = coord(rng);
    sim::TaskGeometry g;
    g.points = {sim::Vec2(x, y)};
    ts.push_back(ccs::Task{"t" + std::to_string(10000 + i), g});
  }
  return ccs::make_problem(std::move(as), std::move(ts));
}

}  // namespace csl::bench
