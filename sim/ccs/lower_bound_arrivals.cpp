#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/ccs/fleet_arrival.h"
#include "sim/ccs/lower_bound_turning.h"
#include "sim/ccs/turn_excess.h"
#include "sim/geometry/dubins.h"
#include "sim/geometry/pose.h"

// Why the turning forest with the fleet's arrivals is a bound of plans DubinsCostModel
// flies (LowerBoundOptions::fleet_arrivals; lower_bound_turning.cpp for the rest):
//   Under that model a leg into a visit point j is the shortest path with free final
//   heading from the pose the vehicle has (sim::task_cost), and the vehicle leaves j with
//   the heading it arrived with (a task without points leaves the pose as it is). So a
//   route's heading at j, theta_j, is the one bin k_j both of j's ends see: the leg out
//   departs in bin k_j, the leg in arrives in k_j (its end's bin, the heading turned by pi,
//   is k_j + bins / 2). For a leg u -> v between points (v a visit point, d = |u v| > 0),
//   its departure bin at u and arrival bin at v are a pair fleet_arrival_possible allows
//   with the fleet's radii [least, R] (fleet_arrival.cpp: a turn then a straight where
//   the bin passes fleet_departure_turns_then_straight with R, every bin when d > 2 R;
//   elsewhere possibly two turns; the bins widened by 1e-9 for the headings' rounding),
//   and the leg flies at least d + row_uv(k_u) + row_vu(m_v)
//   (the bisector halves, as without the option) and at least fleet_leg_least over bin
//   k_u (the least such path over its headings, with the least radius: a larger one's
//   paths are paths of it). So its price
//     min over the allowed pairs (k, m) of max(least_uv(k), d + row_uv(k) + row_vu(m))
//                                          + lambda_u(k) + lambda_v(m)
//   is at most its metres plus lambda at its two ends' bins; without the limit (no bin
//   limited either way, u or v a one-point line, or beyond the fleet_arrival_neighbours
//   nearest: then both ways) the pairs are all pairs and the max its second term. The
//   tree prices the leg {u, v} at the least of its two orientations, at most the one
//   flown. A first leg to a visit point arrives with exactly the heading of
//   dubins_to_point from the agent's pose with its radius (the bins within 1e-9 of it):
//   it flies the Dubins length
//   D, so D + lambda_j at those bins is a price too, and the more of it and the other
//   prices (lower_bound_turning.cpp) is. Every leg's price is then at most its metres plus
//   lambda at its ends' bins (a point end of a leg to an entry or exit, or beyond the
//   nearest, at lambda's least; a first leg at D - F_j: -F_j <= lambda_j(any bin), F_j
//   being at least lambda_j's largest), so over a route the multipliers cancel at every
//   point it passes and what is left at its last point, at most lambda's largest, is taken
//   back by its floor: here max(0, lambda_j's largest) at every point.

namespace csl::ccs::lower_bound_internal {
namespace {

using sim::kTwoPi;

// The direction of q - p in [0, 2 pi).
double direction(const sim::Vec2& p, const sim::Vec2& q) {
  const double u = std::atan2(q.y() - p.y(), q.x() - p.x());
  return u < 0 ? u + kTwoPi : u;
}

void no_limit(int bins, std::int16_t* first, std::int16_t* count) {
  std::fill(first, first + bins, std::int16_t{0});
  std::fill(count, count + bins, static_cast<std::int16_t>(bins));
}

}  // namespace

// (lower_bound_turning.h; also the route cover's turn history)
void limit_arrivals(const sim::Vec2& from, const sim::Vec2& to, double least, double largest, int bins,
                    std::int16_t* first, std::int16_t* count) {
  const double w = kTwoPi / bins;
  const double d = (to - from).norm();
  const double c = direction(from, to);
  // The bins' heading ranges, and x = delta - phi's by the bins' difference (the chord's
  // direction cancels).
  std::vector<HeadingRange> heading(bins);
  std::vector<TurnRange> turn(bins);
  for (int a = 0; a < bins; ++a) {
    heading[a] = heading_range(a * w - kWiden - c, (a + 1) * w + kWiden - c);
    turn[a] = turn_range(-kWiden, w + kWiden, a * w - kWiden, (a + 1) * w + kWiden);
  }
  // Longer than 2 R the arrival is within asin(2 R / d) of the chord (fleet_arrival.cpp,
  // the law of sines): only the bins that near are tested (the others refused), and fewer
  // tests take less time.
  const int chord_bin = std::min(bins - 1, static_cast<int>(c / w));
  const int reach = d > 2 * largest ? static_cast<int>(std::ceil(std::asin(2 * largest / d) / w)) + 1 : bins;
  std::vector<char> allowed(bins);
  for (int k = 0; k < bins; ++k) {
    first[k] = 0;
    count[k] = static_cast<std::int16_t>(bins);
    const bool straight = fleet_departure_turns_then_straight(k * w - kWiden - c, (k + 1) * w + kWiden - c, d, largest);
    int allowed_bins = 0;
    for (int a = 0; a < bins; ++a) {
      const int off = ((a - chord_bin) % bins + bins) % bins;  // from the chord's bin, counter-clockwise
      const bool near = std::min(off, bins - off) <= reach;
      const bool possible = near && fleet_arrival_possible(heading[k], heading[a], turn[((a - k) % bins + bins) % bins],
                                                           d, least, largest, straight);
      allowed[(a + bins / 2) % bins] = possible;
      allowed_bins += possible;
    }
    if (allowed_bins == 0 || allowed_bins == bins) continue;  // none cannot happen (the flown one passes)
    // The longest circular run of refused bins; the range is the rest.
    int gap = 0, gap_end = 0, run = 0;
    for (int i = 0; i < 2 * bins; ++i) {
      run = allowed[i % bins] ? 0 : run + 1;
      if (run > gap) {
        gap = std::min(run, bins);
        gap_end = i % bins;
      }
    }
    first[k] = static_cast<std::int16_t>((gap_end + 1) % bins);
    count[k] = static_cast<std::int16_t>(bins - gap);
  }
}

namespace {

// The least over the pairs the ranges allow (k: the leaving end's bin, m: the arriving
// end's) of max(dep[k] + la[k] + lb[m], a[k] + b[m]): a, b the rows plus the multipliers
// at each end, la, lb the multipliers, dep the least leg over k's headings less the
// straight line.
struct Pair {
  double value = kInfinity;
  int at_from = -1, at_to = -1;
};
struct End {
  const double* row_and_lambda;
  const double* lambda;
  double least_row_and_lambda, least_lambda;
};
Pair least_pair(const End& from, const End& to, const double* dep, const std::int16_t* first,
                const std::int16_t* count, int bins) {
  Pair best;
  for (int k = 0; k < bins; ++k) {
    const double a = from.row_and_lambda[k], whole = dep[k] + from.lambda[k];
    if (std::max(whole + to.least_lambda, a + to.least_row_and_lambda) >= best.value) continue;
    int m = first[k];
    for (int i = 0; i < count[k]; ++i, ++m) {
      if (m == bins) m = 0;
      const double v = std::max(whole + to.lambda[m], a + to.row_and_lambda[m]);
      if (v < best.value) best = {v, k, m};
    }
  }
  return best;
}

}  // namespace

void leg_excess(const sim::Vec2& from, const sim::Vec2& to, double radius, int bins, double* excess) {
  const double w = kTwoPi / bins;
  const double d = (to - from).norm();
  const double c = direction(from, to);
  for (int k = 0; k < bins; ++k) {
    excess[k] = std::max(0.0, fleet_leg_least(k * w - kWiden - c, (k + 1) * w + kWiden - c, d, radius) - d);
  }
}

FleetArrivals fleet_arrivals(const Graph& g, const TurningEnds& t, const Problem& problem, double radius,
                             int limited_nearest) {
  double largest = 0;
  for (const Agent& a : problem.agents) largest = std::max(largest, a.turn_radius);
  const int bins = t.bins;
  FleetArrivals f;
  f.far_rows.assign(t.rows.size(), 0.0);
  f.first.assign(t.neighbours.size() * 2 * bins, 0);
  f.count.assign(t.neighbours.size() * 2 * bins, 0);
  f.departure_excess.assign(t.neighbours.size() * 2 * bins, 0.0);
  for (int j = 0; j < t.points(); ++j) {
    const int u = t.point_nodes[j];
    for (int e = 0; e < t.near; ++e) {
      const std::size_t slot = t.slot(j, e);
      const int v = t.neighbours[slot];
      if (v >= t.n) continue;
      if (t.reverse[slot] >= 0 && t.point_index[v] < j) continue;  // priced from v's slot
      const double d = (g.at[v] - g.at[u]).norm();
      std::int16_t* out_first = &f.first[slot * 2 * bins];
      std::int16_t* out_count = &f.count[slot * 2 * bins];
      double* out_excess = &f.departure_excess[slot * 2 * bins];
      // Limited in either way or in none (a leg is priced at its cheaper orientation).
      bool limited = false;
      if (g.free_arrival[u] && g.free_arrival[v] && d > 0 && e < limited_nearest) {
        limit_arrivals(g.at[u], g.at[v], radius, largest, bins, out_first, out_count);
        limit_arrivals(g.at[v], g.at[u], radius, largest, bins, out_first + bins, out_count + bins);
        limited = std::any_of(out_count, out_count + 2 * bins, [&](std::int16_t k) { return k < bins; });
      }
      if (limited) {
        leg_excess(g.at[u], g.at[v], radius, bins, out_excess);
        leg_excess(g.at[v], g.at[u], radius, bins, out_excess + bins);
      } else {
        no_limit(bins, out_first, out_count);
        no_limit(bins, out_first + bins, out_count + bins);
        if (t.reverse[slot] >= 0) continue;  // the far end's row is v's own slot's
      }
      turn_excess_row(g.at[v], g.at[u], radius, bins, &f.far_rows[slot * bins]);
    }
  }
  // The first legs' arrival headings, exactly as the model flies them.
  const double w = kTwoPi / bins;
  f.start_bins.assign(static_cast<std::size_t>(t.agents) * t.points() * 2, -1);
  for (int a = 0; a < t.agents; ++a) {
    const Agent& agent = problem.agents[a];
    for (int j = 0; j < t.points(); ++j) {
      const int u = t.point_nodes[j];
      if (!g.free_arrival[u]) continue;
      const double psi = sim::normalize_angle(sim::dubins_to_point(agent.pose, g.at[u], agent.turn_radius).end.heading);
      std::int16_t* out = &f.start_bins[(static_cast<std::size_t>(a) * t.points() + j) * 2];
      int found = 0;
      for (int k = 0; k < bins && found < 2; ++k) {
        // psi (or psi - 2 pi, near 2 pi) within the bin widened.
        for (const double h : {psi, psi - kTwoPi}) {
          if (h >= k * w - kWiden && h <= (k + 1) * w + kWiden && found < 2) {
            out[found++] = static_cast<std::int16_t>((k + bins / 2) % bins);
            break;
          }
        }
      }
    }
  }
  return f;
}

void price_fleet_legs(const TurningEnds& t, const FleetArrivals& f, const Multipliers& lambda,
                      const EndTerms& terms, const std::vector<double>& base,
                      const std::vector<double>& dubins_first, const std::vector<double>& start_half,
                      std::vector<double>& offset, Graph& g, std::vector<std::int16_t>& bin_at,
                      std::vector<int>& first_bin) {
  const int n = t.n, near = t.near, agents = t.agents, bins = t.bins;
  // Beyond the nearest, and to entries and exits: lambda's least at a point end.
  for (int v = 0; v < n; ++v) offset[v] = t.point_index[v] >= 0 ? terms.lowest[t.point_index[v]] : 0.0;
  for (int u = 0; u < n; ++u) {
    const std::size_t row = static_cast<std::size_t>(u) * n;
    const auto at_u = static_cast<std::int16_t>(t.point_index[u] >= 0 ? terms.lowest_bin[t.point_index[u]] : -1);
    for (int v = 0; v < n; ++v) {
      g.legs[row + v] = below(base[row + v] + offset[u] + offset[v]);
      bin_at[row + v] = at_u;
    }
  }
  std::vector<double> a(bins), b(bins), la(bins), lb(bins);
  std::vector<double> lambdas(static_cast<std::size_t>(t.points()) * bins);  // [j * bins + k]
  for (int j = 0; j < t.points(); ++j) {
    for (int k = 0; k < bins; ++k) lambdas[static_cast<std::size_t>(j) * bins + k] = lambda.at(j, k);
  }
  for (int j = 0; j < t.points(); ++j) {
    const int u = t.point_nodes[j];
    for (int e = 0; e < near; ++e) {
      const std::size_t slot = t.slot(j, e);
      const int v = t.neighbours[slot];
      if (v >= n) continue;
      const int i = t.point_index[v];
      if (t.reverse[slot] >= 0 && i < j) continue;  // priced from i's slot
      const std::int16_t* first = &f.first[slot * 2 * bins];
      const std::int16_t* count = &f.count[slot * 2 * bins];
      const bool limited = std::any_of(count, count + 2 * bins, [&](std::int16_t k) { return k < bins; });
      Pair best;  // at_from: the bin at u, at_to: at v
      const int back = t.reverse[slot];
      if (!limited && back >= 0) {  // the ends apart, as without the option
        best = {terms.end[slot] + terms.end[static_cast<std::size_t>(back)], terms.choice[slot],
                terms.choice[static_cast<std::size_t>(back)]};
      } else {
        double least_a = kInfinity, least_b = kInfinity;
        for (int k = 0; k < bins; ++k) {
          la[k] = lambdas[static_cast<std::size_t>(j) * bins + k];
          lb[k] = lambdas[static_cast<std::size_t>(i) * bins + k];
          a[k] = t.rows[slot * bins + k] + la[k];
          b[k] = f.far_rows[slot * bins + k] + lb[k];
          least_a = std::min(least_a, a[k]);
          least_b = std::min(least_b, b[k]);
        }
        if (!limited) {
          best.value = least_a + least_b;
          best.at_from = static_cast<int>(std::min_element(a.begin(), a.end()) - a.begin());
          best.at_to = static_cast<int>(std::min_element(b.begin(), b.end()) - b.begin());
        } else {
          const double* excess = &f.departure_excess[slot * 2 * bins];
          const End at_u{a.data(), la.data(), least_a, *std::min_element(la.begin(), la.end())};
          const End at_v{b.data(), lb.data(), least_b, *std::min_element(lb.begin(), lb.end())};
          best = least_pair(at_u, at_v, excess, first, count, bins);
          const Pair other = least_pair(at_v, at_u, excess + bins, first + bins, count + bins, bins);
          if (other.value < best.value) best = {other.value, other.at_to, other.at_from};
        }
      }
      const std::size_t uv = static_cast<std::size_t>(u) * n + v, vu = static_cast<std::size_t>(v) * n + u;
      g.legs[uv] = g.legs[vu] = below(base[uv] + best.value);
      bin_at[uv] = static_cast<std::int16_t>(best.at_from);
      bin_at[vu] = static_cast<std::int16_t>(best.at_to);
    }
    for (int ag = 0; ag < agents; ++ag) {
      const int slot = t.start_slot[static_cast<std::size_t>(j) * agents + ag];
      const double term = slot >= 0 ? terms.end[static_cast<std::size_t>(slot)] : terms.lowest[j];
      const std::size_t leg = static_cast<std::size_t>(ag) * n + u;
      double price = dubins_first[leg] - terms.floor[u];
      int bin = -1;
      if (start_half[leg] + term > price) {
        price = start_half[leg] + term;
        bin = slot >= 0 ? terms.choice[static_cast<std::size_t>(slot)] : terms.lowest_bin[j];
      }
      const std::int16_t* arrival = &f.start_bins[(static_cast<std::size_t>(ag) * t.points() + j) * 2];
      if (arrival[0] >= 0) {  // the bin (or the two) the arrival heading is in
        int m = arrival[0];
        if (arrival[1] >= 0 && lambda.at(j, arrival[1]) < lambda.at(j, m)) m = arrival[1];
        const double exact = dubins_first[leg] + lambda.at(j, m);
        if (exact > price) {
          price = exact;
          bin = m;
        }
      }
      g.first_leg[leg] = price;
      first_bin[leg] = bin;
    }
  }
}

void fleet_subgradient(const TurningEnds& t, const std::vector<std::int16_t>& bin_at,
                       const std::vector<int>& first_bin, const std::vector<int>& parents,
                       std::vector<double>& grad) {
  const int n = t.n, half = t.half;
  std::fill(grad.begin(), grad.end(), 0.0);
  auto count = [&](int j, int b) {
    if (j < 0 || b < 0) return;
    if (b < half) grad[static_cast<std::size_t>(j) * half + b] += 1;
    else grad[static_cast<std::size_t>(j) * half + b - half] -= 1;
  };
  for (int v = 0; v < n; ++v) {
    const int p = parents[v];
    if (p < 0) continue;
    if (p >= n) {
      count(t.point_index[v], first_bin[static_cast<std::size_t>(p - n) * n + v]);
      continue;
    }
    count(t.point_index[v], bin_at[static_cast<std::size_t>(v) * n + p]);
    count(t.point_index[p], bin_at[static_cast<std::size_t>(p) * n + v]);
  }
}

}  // namespace csl::ccs::lower_bound_internal
