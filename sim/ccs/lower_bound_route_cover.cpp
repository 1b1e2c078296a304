#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "sim/ccs/lower_bound_route_cover.h"

// Why the route cover is a bound (lower_bound.h; lower_bound.cpp for the notation):
//   A plan of makespan T gives each agent one route from its pose, of at most v_a T
//   metres to its last visit point, and every visit point is on some route. Give the
//   points prizes u >= 0 summing to 1: the routes then collect at least 1 in all. So if
//   P_a(u, T), the most agent a can collect on a route of at most v_a T metres, sums over
//   the agents to less than 1, no plan has makespan T, and T* > T.
//   P_a is computed over a superset of those routes, so it is never below the true most:
//   - a route's first leg is at least its pose's Dubins path with a free final heading
//     (Graph::first_leg, as in the other parts), every other leg at least the straight
//     line, with turns (lower_bound_cover_turning.cpp) plus the turn at the points it
//     passes between two of their nearest; for plans DubinsCostModel flies (the fleet's
//     arrivals) the first leg arrives with the heading its path has, so the second leg to
//     one of the first point's turning nearest, and the third to one of the second's, are
//     their flights from there, less what the turning table prices at the last one's end
//     (FirstTurns);
//   - every leg but the first is rounded down to whole buckets, and the budget v_a T less
//     the first leg is rounded down too: a sum of legs rounded down is at most the sum
//     rounded down, so every route within the budget is within the bucketed one;
//   - a route may pass a point again (and collect its prize again), except straight back
//     to the point it came from (with turns) or to a point in its memory (CoverGraph::
//     memory: points near where it is that it passed since it last left their
//     neighbourhood): every route that passes each point once is among them (its memory
//     holds only points it passed);
//   - a leg from j to a point beyond j's nearest is priced at the straight line to the
//     nearest of those beyond (never more than its own) and may go on from any point:
//     the best from any point with that budget (the prizes only grow with the budget);
//   - points within a bucket of a kept point are left out (a bound of the rest: leaving
//     a point out of a route never lengthens it: a flown path through the points it keeps
//     is no shorter than the legs priced between them), so every leg is at least a bucket
//     and the tables fill budget by budget.
//   The bound is the least T whose routes reach 1 (bisection, keeping its lower end), for
//   the best u found: any u gives a bound, and subgradient steps on u (multiplicative: the
//   points the best routes miss gain, those they pass twice lose) find a good one.

namespace csl::ccs::lower_bound_internal {

std::int32_t CoverGraph::buckets(double metres) const {
  return static_cast<std::int32_t>(std::min(std::floor(metres / bucket), 1e9));
}

CoverGraph cover_graph(const Graph& g, double bucket, int neighbours, int memory) {
  CoverGraph c;
  c.bucket = bucket;
  for (int v = 0; v < g.size(); ++v) {
    if (g.role[v] != Role::Point) continue;
    const bool near = std::any_of(c.node.begin(), c.node.end(),
                                  [&](int w) { return (g.at[w] - g.at[v]).norm() < bucket; });
    if (!near) c.node.push_back(v);
  }
  const int p = c.size();
  const int k = std::clamp(std::min(neighbours, p - 1), 0, 100);
  c.neighbours = k;
  c.near_to.resize(static_cast<std::size_t>(p) * k);
  c.near_metres.resize(c.near_to.size());
  c.near_w.resize(c.near_to.size());
  c.far_w.assign(p, std::numeric_limits<std::int32_t>::max());
  std::vector<std::pair<double, int>> by_distance;
  for (int j = 0; j < p; ++j) {
    by_distance.clear();
    for (int i = 0; i < p; ++i) {
      if (i != j) by_distance.emplace_back((g.at[c.node[i]] - g.at[c.node[j]]).norm(), i);
    }
    const auto kept = by_distance.begin() + std::min<std::ptrdiff_t>(k + 1, by_distance.size());
    std::partial_sort(by_distance.begin(), kept, by_distance.end());
    for (int i = 0; i < k; ++i) {
      const std::size_t s = static_cast<std::size_t>(j) * k + i;
      c.near_to[s] = by_distance[i].second;
      c.near_metres[s] = by_distance[i].first;
      c.near_w[s] = c.buckets(by_distance[i].first);
    }
    if (static_cast<int>(by_distance.size()) > k) c.far_w[j] = c.buckets(by_distance[k].first);
  }
  // The memory's masks: bit b of a mask at j is j's b-th nearest.
  c.memory = std::clamp(memory, 1, std::min(kMostMemory, k + 1));
  const int bits = c.memory - 1, masks = c.masks();
  auto bit_at = [&](int l, int x) {  // x's bit in l's masks, or -1
    for (int b = 0; b < bits; ++b) {
      if (c.near_to[c.slot(l, b)] == x) return b;
    }
    return -1;
  };
  c.remembered.assign(c.near_to.size() * masks, 0);
  c.same_after.assign(c.near_to.size(), -1);
  std::vector<int> bit_in_l(bits + 1);  // j's nearest (and j itself, last) in l's masks
  for (int j = 0; j < p; ++j) {
    for (int e = 0; e < k; ++e) {
      const int l = c.near_to[c.slot(j, e)];
      for (int b = 0; b < bits; ++b) bit_in_l[b] = bit_at(l, c.near_to[c.slot(j, b)]);
      bit_in_l[bits] = bit_at(l, j);
      for (int mask = 0; mask < masks; ++mask) {
        int next = bit_in_l[bits] >= 0 ? 1 << bit_in_l[bits] : 0;
        bool passed = false;
        for (int b = 0; b < bits; ++b) {
          if ((mask >> b & 1) == 0) continue;
          passed = passed || b == e;  // l is j's e-th nearest
          if (bit_in_l[b] >= 0) next |= 1 << bit_in_l[b];
        }
        c.remembered[c.slot(j, e) * masks + mask] = static_cast<std::int16_t>(passed ? -1 : next);
      }
      const std::int16_t* after = &c.remembered[c.slot(j, e) * masks];
      c.same_after[c.slot(j, e)] = std::all_of(after, after + masks, [&](std::int16_t a) { return a == after[0]; })
                                       ? after[0]
                                       : std::int16_t{-1};
    }
  }
  return c;
}

namespace {

// The fleet's largest turn radius where the turning table prices each turn by the
// headings legs arrive with (plans DubinsCostModel flies, LowerBoundOptions::
// fleet_arrivals): when every node is a visit point and none is left out (a leg passing a
// point left out, or a line or sweep, could arrive with any heading), and the points are
// far apart: most nearest points more than 2 R away, where its rule prices more (measured:
// +0.3 % to +2 % at 100 x 10 and 30 x 3 in a 10 km square, -0.3 % at 1,000 x 100 there,
// points ~160 m apart against 2 R = 300 m); else 0.
double arrival_radius(const Graph& g, const CoverGraph& c, const Problem& problem,
                      const LowerBoundOptions& options) {
  if (!options.fleet_arrivals || c.size() != g.size() || c.neighbours == 0 ||
      !std::all_of(g.free_arrival.begin(), g.free_arrival.end(), [](unsigned char f) { return f != 0; })) {
    return 0;
  }
  double largest = 0;
  for (const Agent& a : problem.agents) largest = std::max(largest, a.turn_radius);
  int far_apart = 0;
  for (int j = 0; j < c.size(); ++j) far_apart += c.near_metres[c.slot(j, 0)] > 2 * largest;
  return 2 * far_apart > c.size() ? largest : 0;
}

// The bound with times in [0, ceiling]; none if the routes cannot collect every point
// within the ceiling under equal prizes (the caller raises it).
std::optional<double> cover_within(const Graph& g, const Problem& problem, double ceiling,
                                   double radius, const LowerBoundOptions& options) {
  const int agents = static_cast<int>(problem.agents.size());
  double fastest = 0;
  for (const Agent& a : problem.agents) fastest = std::max(fastest, a.speed);
  const CoverGraph c =
      cover_graph(g, fastest * ceiling / options.route_cover_buckets, options.route_cover_neighbours,
                  options.route_cover_memory);
  const int p = c.size();
  if (p == 0 || p > options.route_cover_max_points) return 0.0;
  // Two rows more than the budget at the ceiling, for rounding.
  const int rows = options.route_cover_buckets + 2;
  const double arrivals = radius > 0 ? arrival_radius(g, c, problem, options) : 0;
  // With the fleet's arrivals each first leg's heading is known: the turns at a route's
  // first two points are flown too (FirstTurns).
  const FirstTurns first =
      arrivals > 0 ? first_turns(g, c, problem, options.route_cover_turn_neighbours, radius,
                                 options.turn_headings, arrivals)
                   : FirstTurns{};
  const std::unique_ptr<PrizeTable> table =
      radius > 0 ? turning_table(g, c, rows, options.route_cover_turn_neighbours, radius,
                                 options.turn_headings, arrivals,
                                 options.route_cover_turn_history >= 2 &&
                                     p <= options.route_cover_history_max_points,
                                 arrivals > 0 ? &first : nullptr)
                 : straight_table(c, rows);
  const int n = g.size();

  // The most agent a collects within `time` seconds, and where that route starts.
  auto most = [&](int a, double time, int* row, int* start, double* start_left) {
    double value = 0;
    const double metres = problem.agents[a].speed * time;
    for (int j = 0; j < p; ++j) {
      const double left = metres - g.first_leg[static_cast<std::size_t>(a) * n + c.node[j]];
      if (!(left >= 0)) continue;
      const int m = std::min(rows - 1, static_cast<int>(std::floor(left / c.bucket)));
      const double v = table->most_from(a, j, left, m);
      if (v > value) {
        value = v;
        if (row != nullptr) *row = m, *start = j, *start_left = left;
      }
    }
    return value;
  };
  // sum u = 1 up to rounding (the tables round up); a sum below this is short of it.
  constexpr double kShort = 1 - 1e-9;
  auto short_of_one = [&](double time) {
    double sum = 0;
    for (int a = 0; a < agents && sum < kShort; ++a) sum += most(a, time, nullptr, nullptr, nullptr);
    return sum < kShort;
  };

  // The least time whose routes under the filled table reach 1 (below `*low` they do not).
  auto least_time = [&](double* low) {
    double lo = 0, high = ceiling;
    for (int s = 0; s < 60 && high - lo > 1e-9 * ceiling; ++s) {
      const double mid = (lo + high) / 2;
      (short_of_one(mid) ? lo : high) = mid;
    }
    *low = lo;
    return high;
  };
  // Each agent's best route within `time` under the filled table, kept for the column
  // generation below (if it runs); `cover` counts their visits. Returns what they collect.
  const bool generating = options.route_cover_lp_steps > 0;
  CoverRoutes found(p, agents);
  std::vector<int> visits(p);
  auto best_routes = [&](double time, std::vector<int>& cover) {
    std::fill(cover.begin(), cover.end(), 0);
    double collects = 0;
    for (int a = 0; a < agents; ++a) {
      int row = 0, start = -1;
      double left = 0;
      const double value = most(a, time, &row, &start, &left);
      if (!(value > 0)) continue;
      collects += value;
      std::fill(visits.begin(), visits.end(), 0);
      table->route_from(a, start, left, row, visits);
      for (int j = 0; j < p; ++j) cover[j] += visits[j];
      if (generating) found.add(a, time, visits);
    }
    return collects;
  };

  std::vector<double> u(p, 1.0 / p), best_u = u;
  std::vector<int> cover(p);
  double bound = 0;
  // Steps from 0.2 down to 0.01, geometrically (measured on the benchmark's instances:
  // larger first steps only scatter the prizes, smaller last ones gain under 0.2 %).
  constexpr double kFirstStep = 0.2, kLastStep = 0.01;
  const int iterations = options.route_cover_iterations;
  const double shrink = std::pow(kLastStep / kFirstStep, 1.0 / std::max(1, iterations - 1));
  double step = kFirstStep;
  for (int it = 0; it < iterations; ++it, step *= shrink) {
    table->fill(u);
    if (short_of_one(ceiling)) {
      if (it == 0) return std::nullopt;
      return ceiling;
    }
    double low = 0;
    const double high = least_time(&low);
    if (low > bound) bound = low, best_u = u;
    // The points the best routes at `high` miss gain, those they pass twice lose.
    best_routes(high, cover);
    double sum = 0;
    for (int j = 0; j < p; ++j) sum += (u[j] *= std::exp(step * (1 - cover[j])));
    for (double& x : u) x /= sum;
  }
  if (iterations <= 0 || !generating) return bound;

  // Column generation (docs/CCS.md, "The cover's LP"): the steps above stop short of the
  // prizes the LP over these routes would choose. Bisect on times above the bound: at T,
  // the prizes under which the routes found so far collect least (CoverRoutes: the
  // restricted master), moved half way from the best prizes yet at T (Wentges'
  // smoothing), are priced by the table; routes short of 1 make T the bound, else their
  // best routes join the others, and when those would not change what the master's
  // prizes collect the master's prizes are priced themselves. When the routes found
  // reach 1 under every prize the master tries, or after route_cover_lp_rounds rounds, T
  // is taken as reachable (the upper end): never the bound, which only ever is a time
  // the table priced short of 1.
  constexpr double kBracket = 0.08;  // the LP was 1-2 % above the steps' bound (docs/CCS.md)
  constexpr int kMasterSteps = 2000;
  // Within the ceiling: the table's rows end there (a time beyond it would be priced at
  // the ceiling's budget, too little).
  double reachable = std::min(bound * (1 + kBracket), ceiling);
  std::vector<double> centre = best_u, tried(p);
  // The table's sum at T under `prizes`, their routes joining the master's.
  auto price = [&](double time, const std::vector<double>& prizes) {
    table->fill(prizes);
    return best_routes(time, cover);
  };
  for (int halving = 0; halving < options.route_cover_lp_steps && bound > 0; ++halving) {
    const double time = (bound + reachable) / 2;
    bool short_of = false;
    double centre_collects = std::numeric_limits<double>::infinity();
    for (int round = 0; round < options.route_cover_lp_rounds && !short_of; ++round) {
      double master = 0;
      const std::vector<double> least = found.least_prizes(time, centre, kMasterSteps, &master);
      if (!(master < kShort)) break;
      for (int j = 0; j < p; ++j) tried[j] = (centre[j] + least[j]) / 2;
      const double collects = price(time, tried);
      if (collects < centre_collects) centre = tried, centre_collects = collects;
      if (collects < kShort) {
        short_of = true;
      } else if (!(found.collects(time, least) > master * (1 + 1e-9))) {
        const double at_least = price(time, least);
        if (at_least < centre_collects) centre = least, centre_collects = at_least;
        short_of = at_least < kShort;
      }
    }
    (short_of ? bound : reachable) = time;
  }
  return bound;
}

}  // namespace

double route_cover(const Graph& g, const Problem& problem, double known, double radius,
                   const LowerBoundOptions& options) {
  const bool moving = std::any_of(problem.agents.begin(), problem.agents.end(),
                                  [](const Agent& a) { return a.speed > 0; });
  if (!(known > 0) || !moving || options.route_cover_iterations <= 0 ||
      options.route_cover_buckets <= 0) {
    return 0;
  }
  // The times tried lie in [0, ceiling], in buckets of the fastest agent's metres over
  // it: 1.5 x the bound known (the cover is rarely above), doubled while the routes
  // cannot collect every point even then under equal prizes (if they cannot under later
  // prizes, the ceiling is the bound); at most 2^20 x.
  constexpr int kRaises = 20;
  double ceiling = 1.5 * known;
  for (int raised = 0; raised < kRaises; ++raised, ceiling *= 2) {
    if (const std::optional<double> found = cover_within(g, problem, ceiling, radius, options)) {
      return *found;
    }
  }
  return ceiling / 2;
}

}  // namespace csl::ccs::lower_bound_internal
