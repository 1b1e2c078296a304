#pragma once
// Random problems for the CCS tests: visit points in a square, agents with random poses.
#include <random>
#include <string>

#include "sim/ccs/problem.h"

namespace csl::ccs::testing {

inline std::string numbered(char prefix, int i) {
  std::string s(1, prefix);
  if (i < 100) s += '0';
  if (i < 10) s += '0';
  return s + std::to_string(i);
}

inline sim::TaskGeometry visit(double x, double y) {
  sim::TaskGeometry g;
  g.kind = ir::PrimitiveKind::VisitPoint;
  g.points = {sim::Vec2(x, y)};
  return g;
}

inline Problem random_problem(int agents, int tasks, unsigned seed, double side = 10000) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0, side);
  std::uniform_real_distribution<double> angle(0, 6.283185307179586);
  std::vector<Agent> as;
  for (int i = 0; i < agents; ++i) {
    as.push_back(Agent{numbered('a', i), sim::Pose{sim::Vec2(coord(rng), coord(rng)), angle(rng)},
                       20, 150});
  }
  std::vector<Task> ts;
  for (int i = 0; i < tasks; ++i) ts.push_back(Task{numbered('t', i), visit(coord(rng), coord(rng))});
  return make_problem(std::move(as), std::move(ts));
}

}  // namespace csl::ccs::testing
