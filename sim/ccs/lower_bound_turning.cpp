#include "sim/ccs/lower_bound_turning.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "sim/ccs/turn_excess.h"

// Why the turning forest is a bound (lower_bound.cpp for the notation and the flown paths):
//   - turning forest: cut every leg where it first crosses the bisector of its ends; each
//     half is at least half the straight line plus its end's term (turn_excess.cpp), the
//     halves disjoint, so a route flies at least its straight legs (or, for a leg touching
//     an entry or exit, the tabled leg whole, its point end's term dropped), its start's
//     term on the first leg, and at every point j it passes through with heading theta in
//     bin k its two ends' terms there: the leg from its previous node a at least
//     row_ja(k + bins/2) (the row of a leg from j, turned by pi), the leg to its next b at
//     least row_jb(k); with lambda_j antisymmetric, lambda_j(k + bins/2) + lambda_j(k) = 0
//     can be added, so the two are at least t_j(a) + t_j(b), t_j(v) = min over bins m of
//     row_jv(m) + lambda_j(m) (for a v beyond the nearest, or an entry or exit, at least
//     lambda_j's least, since rows are >= 0, and for an entry or exit the pair's sum is
//     still at most row_ja(k + bins/2) as lambda's least is at most -lambda_j(k + bins/2)).
//     At its last point j, nothing: the tree's legs there carry t_j(prev) <= F_j, the
//     largest end term (beyond the nearest: at most lambda's largest, the own bin's row
//     being 0), and j has degree 1, so penalties pi_j >= max(0, F_j) take it back in
//     pi_j (degree - 2) (for degree 2 it is 0). A first leg to j carries either the
//     start's half plus t_j(start), or the Dubins path (at most the leg) less max(0, F_j)
//     (at least what j's other leg carries from j's end); both hold, so the more does.
//     So for any lambda, and penalties pi >= the floors (>= 0 elsewhere, as in the path
//     forest), the tree under c + pi less 2 sum pi is below every forest of routes.

namespace csl::ccs::lower_bound_internal {
namespace {

// Each point's nearest points and starts with their rows, and where each pair is seen
// from its other end.
TurningEnds nearest_ends(const Graph& g, const Problem& problem, double radius,
                         const LowerBoundOptions& options) {
  TurningEnds t;
  t.n = g.size();
  t.agents = g.starts;
  t.bins = std::max(2, options.turn_headings + options.turn_headings % 2);
  t.half = t.bins / 2;
  const int n = t.n, agents = t.agents, bins = t.bins;
  for (int v = 0; v < n; ++v) {
    if (g.role[v] == Role::Point) t.point_nodes.push_back(v);
  }
  const int np = t.points();
  t.point_index.assign(n, -1);
  for (int j = 0; j < np; ++j) t.point_index[t.point_nodes[j]] = j;
  auto position = [&](int id) { return id < n ? g.at[id] : problem.agents[id - n].pose.position; };
  t.near = std::min(options.turn_neighbours, np - 1 + agents);
  const int near = t.near;
  t.all_near = near == np - 1 + agents;
  t.neighbours.resize(static_cast<std::size_t>(np) * near);
  t.rows.resize(static_cast<std::size_t>(np) * near * bins);
  std::vector<std::pair<double, int>> by_distance;
  for (int j = 0; j < np; ++j) {
    by_distance.clear();
    const sim::Vec2 at = g.at[t.point_nodes[j]];
    for (int i = 0; i < np; ++i) {
      if (i != j) by_distance.emplace_back((g.at[t.point_nodes[i]] - at).squaredNorm(), t.point_nodes[i]);
    }
    for (int a = 0; a < agents; ++a) {
      by_distance.emplace_back((problem.agents[a].pose.position - at).squaredNorm(), n + a);
    }
    std::partial_sort(by_distance.begin(), by_distance.begin() + near, by_distance.end());
    for (int e = 0; e < near; ++e) {
      const std::size_t slot = t.slot(j, e);
      t.neighbours[slot] = by_distance[e].second;
      turn_excess_row(at, position(by_distance[e].second), radius, bins, &t.rows[slot * bins]);
    }
  }
  t.reverse.assign(t.neighbours.size(), -1);
  t.start_slot.assign(static_cast<std::size_t>(np) * agents, -1);
  for (int j = 0; j < np; ++j) {
    for (int e = 0; e < near; ++e) {
      const std::size_t slot = t.slot(j, e);
      const int v = t.neighbours[slot];
      if (v >= n) {
        t.start_slot[static_cast<std::size_t>(j) * agents + (v - n)] = static_cast<int>(slot);
        continue;
      }
      const int i = t.point_index[v];
      for (int f = 0; f < near; ++f) {
        if (t.neighbours[t.slot(i, f)] == t.point_nodes[j]) t.reverse[slot] = i * near + f;
      }
    }
  }
  return t;
}

// [a * n + node]: a first leg's start half, the straight line plus the start's term (its
// heading fixed), for every point node (infinite elsewhere).
std::vector<double> start_halves(const Graph& g, const TurningEnds& t, const Problem& problem,
                                 double radius) {
  std::vector<double> start_half(static_cast<std::size_t>(t.agents) * t.n, kInfinity);
  for (int a = 0; a < t.agents; ++a) {
    const sim::Pose& pose = problem.agents[a].pose;
    for (int node : t.point_nodes) {
      const sim::Vec2 d = g.at[node] - pose.position;
      // The heading's angle off the leg, in [0, pi] (normalize_angle is [0, 2 pi)).
      const double off = std::abs(std::remainder(pose.heading - std::atan2(d.y(), d.x()), 2 * std::numbers::pi));
      start_half[static_cast<std::size_t>(a) * t.n + node] =
          d.norm() + line_reach_excess(std::max(0.0, off - 1e-12), d.norm() / 2, radius);
    }
  }
  return start_half;
}

// The terms: min over the bins of row + lambda; beyond the nearest, at least lambda's
// least (rows are >= 0), at most its largest (the own bin's row is 0).
// With the fleet's arrivals the floor is at least lambda's largest (lower_bound_arrivals.cpp).
void price_ends(const TurningEnds& t, const Multipliers& lambda, bool fleet, EndTerms& terms,
                std::vector<double>& lam_j) {
  const int bins = t.bins, near = t.near;
  for (int j = 0; j < t.points(); ++j) {
    double lo = kInfinity, hi = -kInfinity;
    for (int b = 0; b < bins; ++b) {
      const double l = lambda.at(j, b);
      lam_j[b] = l;
      if (l < lo) {
        lo = l;
        terms.lowest_bin[j] = b;
      }
      hi = std::max(hi, l);
    }
    terms.lowest[j] = lo;
    double largest = t.all_near && !fleet ? -kInfinity : hi;
    for (int e = 0; e < near; ++e) {
      const std::size_t slot = t.slot(j, e);
      const double* row = &t.rows[slot * bins];
      double term = kInfinity;
      int c = 0;
      for (int b = 0; b < bins; ++b) {
        const double v = row[b] + lam_j[b];
        if (v < term) {
          term = v;
          c = b;
        }
      }
      terms.end[slot] = term;
      terms.choice[slot] = c;
      largest = std::max(largest, term);
    }
    terms.floor[t.point_nodes[j]] = std::max(0.0, largest);
  }
}

// The legs under the terms: straight or tabled (`base`), plus each point end's term
// (lambda's least beyond the nearest, the nearest's terms written over it); the first
// legs the more of the Dubins path less the point's floor and the start's half plus the
// point's end.
void price_turning_legs(const TurningEnds& t, const EndTerms& terms, const std::vector<double>& base,
                        const std::vector<double>& dubins_first, const std::vector<double>& start_half,
                        std::vector<double>& offset, Graph& g) {
  const int n = t.n, near = t.near, agents = t.agents;
  for (int v = 0; v < n; ++v) offset[v] = t.point_index[v] >= 0 ? terms.lowest[t.point_index[v]] : 0.0;
  for (int u = 0; u < n; ++u) {
    const std::size_t row = static_cast<std::size_t>(u) * n;
    for (int v = 0; v < n; ++v) g.legs[row + v] = below(base[row + v] + offset[u] + offset[v]);
  }
  for (int j = 0; j < t.points(); ++j) {
    const int u = t.point_nodes[j];
    for (int e = 0; e < near; ++e) {
      const std::size_t slot = t.slot(j, e);
      const int v = t.neighbours[slot];
      if (v >= n) continue;
      const int back = t.reverse[slot];  // u among v's nearest, or -1
      const double at_v = back >= 0 ? terms.end[static_cast<std::size_t>(back)] : offset[v];
      const float leg = below(base[static_cast<std::size_t>(u) * n + v] + terms.end[slot] + at_v);
      g.legs[static_cast<std::size_t>(u) * n + v] = g.legs[static_cast<std::size_t>(v) * n + u] = leg;
    }
    for (int a = 0; a < agents; ++a) {
      const int slot = t.start_slot[static_cast<std::size_t>(j) * agents + a];
      const double term = slot >= 0 ? terms.end[static_cast<std::size_t>(slot)] : terms.lowest[j];
      const std::size_t i = static_cast<std::size_t>(a) * n + u;
      g.first_leg[i] = std::max(dubins_first[i] - terms.floor[u], start_half[i] + term);
    }
  }
}

// The multipliers' subgradient (into grad): per point, the tree's ends choosing each bin
// less those choosing its opposite.
void multipliers_subgradient(const TurningEnds& t, const EndTerms& terms,
                             const std::vector<int>& parents, std::vector<double>& grad) {
  const int n = t.n, near = t.near, half = t.half;
  std::fill(grad.begin(), grad.end(), 0.0);
  auto count = [&](int j, int v) {
    int b = terms.lowest_bin[j];
    for (int e = 0; e < near; ++e) {
      if (t.neighbours[t.slot(j, e)] == v) b = terms.choice[t.slot(j, e)];
    }
    if (b < half) grad[static_cast<std::size_t>(j) * half + b] += 1;
    else grad[static_cast<std::size_t>(j) * half + b - half] -= 1;
  };
  for (int v = 0; v < n; ++v) {
    const int p = parents[v];
    if (p < 0) continue;
    if (t.point_index[v] >= 0) count(t.point_index[v], p);
    if (p < n && t.point_index[p] >= 0) count(t.point_index[p], v);
  }
}

}  // namespace

// The path forest with every leg's terms at the visit points it joins (turn_excess_row),
// each end choosing its own heading bin, the ends' agreement through a point relaxed by
// antisymmetric multipliers lambda_j(k) = -lambda_j(k + bins / 2), improved by subgradient
// steps with the degree penalties (the best value is kept; lambda = 0 is the path forest
// with the first legs' halves).
double turning_forest(Graph g, const Problem& problem, double radius, const LowerBoundOptions& options) {
  const TurningEnds t = nearest_ends(g, problem, radius, options);
  const int n = t.n, agents = t.agents, np = t.points();
  std::vector<double> base(static_cast<std::size_t>(n) * n);
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) base[static_cast<std::size_t>(u) * n + v] = u == v ? kInfinity : g.leg(u, v);
  }
  const std::vector<double> dubins_first = g.first_leg;
  const std::vector<double> start_half = start_halves(g, t, problem, radius);
  Multipliers lambda{.half = t.half, .stored = std::vector<double>(static_cast<std::size_t>(np) * t.half, 0.0)};
  EndTerms terms{.end = std::vector<double>(t.neighbours.size()),
                 .choice = std::vector<int>(t.neighbours.size()),
                 .lowest = std::vector<double>(np),
                 .lowest_bin = std::vector<int>(np),
                 .floor = std::vector<double>(n + agents, 0.0)};
  std::vector<double> offset(n), pi(n + agents, 0.0), used(n + agents), lam_j(t.bins);
  std::vector<double> grad(lambda.stored.size());
  std::vector<int> degree, parents;
  g.legs.resize(base.size());
  // With the fleet's arrivals (lower_bound_arrivals.cpp): the limits, and the bins the
  // legs take at their ends.
  // (The bins are kept as 16-bit numbers there: up to 4,096 bins, else without the option.)
  const bool fleet = options.fleet_arrivals && t.bins <= 4096;
  FleetArrivals arrivals;
  std::vector<std::int16_t> bin_at;
  std::vector<int> first_bin;
  if (fleet) {
    arrivals = fleet_arrivals(g, t, problem, radius, options.fleet_arrival_neighbours);
    bin_at.resize(base.size());
    first_bin.resize(g.first_leg.size());
  }
  double best = -kInfinity, step = 0;
  constexpr int kPatience = 10;
  int since_improved = 0;
  const int iterations = options.turning_iterations;
  for (int k = 0; k <= iterations; ++k) {
    price_ends(t, lambda, fleet, terms, lam_j);
    if (fleet) {
      price_fleet_legs(t, arrivals, lambda, terms, base, dubins_first, start_half, offset, g, bin_at, first_bin);
    } else {
      price_turning_legs(t, terms, base, dubins_first, start_half, offset, g);
    }
    for (int v = 0; v < n + agents; ++v) used[v] = terms.floor[v] + pi[v];
    double value = spanning_tree(g, used, degree, &parents);
    for (int v = 0; v < n + agents; ++v) value -= 2 * used[v];
    if (k == 0) step = 0.2 * std::max(0.0, value) / std::max(1, n);
    if (k == 0 || value > best + 1e-12 * std::abs(best)) {
      best = value;
      since_improved = 0;
    } else if (++since_improved >= kPatience) {
      step /= 2;
      since_improved = 0;
    }
    if (k == iterations) break;
    // Subgradients: the degrees' excess over 2, and the ends' bins.
    for (int v = 0; v < n + agents; ++v) pi[v] = std::max(0.0, pi[v] + step * (degree[v] - 2));
    if (fleet) {
      fleet_subgradient(t, bin_at, first_bin, parents, grad);
    } else {
      multipliers_subgradient(t, terms, parents, grad);
    }
    // (A fifth of the penalties' step: after 300 steps at 100 x 10 / 1,000 x 100, 0.1 of
    // it gives 0.1 % / 0.3 % less, 0.5 0.3 % less / the same, 1 0.7 % / 0.1 % less.)
    for (std::size_t i = 0; i < grad.size(); ++i) lambda.stored[i] += 0.2 * step * grad[i];
  }
  return best;
}

}  // namespace csl::ccs::lower_bound_internal
