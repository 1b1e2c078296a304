#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/ccs/lower_bound_route_cover.h"

// The restricted master of the cover's column generation (lower_bound_route_cover.cpp):
// over the routes found so far, the prizes u on the simplex minimising
//   F(u) = sum over the agents a of max over a's routes R of u . R
// (a convex, piecewise linear function: its minimum is the restricted master LP's
// value). F is minimised by entropic mirror descent, the multiplicative steps the
// subgradient phase takes, with each step's direction smoothed over the steps before
// (deflection: the best routes jump between vertices, their average moves). Any prizes
// are fine for the bound, which only ever comes from pricing them with the tables.

namespace csl::ccs::lower_bound_internal {

void CoverRoutes::add(int agent, double time, const std::vector<int>& visits) {
  const std::size_t first = visits_.size();
  for (int j = 0; j < points_; ++j) {
    if (visits[j] > 0) visits_.emplace_back(j, visits[j]);
  }
  routes_.push_back(Route{agent, time, first, visits_.size()});
}

double CoverRoutes::collected(double time, const std::vector<double>& u,
                              std::vector<double>* counts) const {
  std::vector<double> best(agents_, 0.0);
  std::vector<const Route*> best_route(agents_, nullptr);
  for (const Route& r : routes_) {
    if (r.time > time) continue;
    double v = 0;
    for (std::size_t i = r.first; i < r.end; ++i) v += visits_[i].second * u[visits_[i].first];
    if (v > best[r.agent]) best[r.agent] = v, best_route[r.agent] = &r;
  }
  double sum = 0;
  for (const double b : best) sum += b;
  if (counts != nullptr) {
    std::fill(counts->begin(), counts->end(), 0.0);
    for (const Route* r : best_route) {
      if (r == nullptr) continue;
      for (std::size_t i = r->first; i < r->end; ++i) (*counts)[visits_[i].first] += visits_[i].second;
    }
  }
  return sum;
}

std::vector<double> CoverRoutes::least_prizes(double time, std::vector<double> start, int steps,
                                              double* value) const {
  // Steps from 0.2 down to 0.002 geometrically, each direction half the last one's (the
  // subgradient phase's first step; smaller last steps settle on the master's minimum).
  constexpr double kFirstStep = 0.2, kLastStep = 0.002, kDeflection = 0.5;
  std::vector<double> u = std::move(start), counts(points_), direction(points_, 0.0);
  std::vector<double> best = u;
  double least = collected(time, u, nullptr);
  const double shrink = std::pow(kLastStep / kFirstStep, 1.0 / std::max(1, steps - 1));
  double step = kFirstStep;
  for (int s = 0; s < steps; ++s, step *= shrink) {
    const double f = collected(time, u, &counts);
    if (f < least) least = f, best = u;
    double sum = 0;
    for (int j = 0; j < points_; ++j) {
      direction[j] = kDeflection * direction[j] + (1 - kDeflection) * (1 - counts[j]);
      sum += (u[j] *= std::exp(step * direction[j]));
    }
    for (double& x : u) x /= sum;
  }
  if (const double f = collected(time, u, nullptr); f < least) least = f, best = u;
  *value = least;
  return best;
}

}  // namespace csl::ccs::lower_bound_internal
