#include "sim/ccs/giant_route.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace csl::ccs {
namespace {

// The price of corner b on the way a -> b -> c: turn_metres x the heading change (rad).
double corner(const sim::Vec2& a, const sim::Vec2& b, const sim::Vec2& c, double turn_metres) {
  const sim::Vec2 in = b - a, out = c - b;
  if (in.squaredNorm() == 0 || out.squaredNorm() == 0) return 0;
  const double cross = in.x() * out.y() - in.y() * out.x();
  return turn_metres * std::abs(std::atan2(cross, in.dot(out)));
}

// The tour's nearest-neighbour start from points[0], ties by index (deterministic).
std::vector<int> nearest_neighbour_tour(const std::vector<sim::Vec2>& points) {
  const int n = static_cast<int>(points.size());
  std::vector<int> tour(n);
  for (int k = 0; k < n; ++k) tour[k] = k;
  for (int k = 1; k < n; ++k) {
    const sim::Vec2& at = points[tour[k - 1]];
    int best = k;
    double best_d = std::numeric_limits<double>::infinity();
    for (int m = k; m < n; ++m) {
      const double d = (points[tour[m]] - at).squaredNorm();
      if (d < best_d || (d == best_d && tour[m] < tour[best])) {
        best_d = d;
        best = m;
      }
    }
    std::swap(tour[k], tour[best]);
  }
  return tour;
}

// Every point's `k` nearest other points (straight line), nearest first.
std::vector<std::vector<int>> neighbour_lists(const std::vector<sim::Vec2>& points, int k) {
  const int n = static_cast<int>(points.size());
  std::vector<std::vector<int>> lists(n);
  std::vector<std::pair<double, int>> by_distance;
  for (int p = 0; p < n; ++p) {
    by_distance.clear();
    for (int q = 0; q < n; ++q) {
      if (q != p) by_distance.emplace_back((points[q] - points[p]).squaredNorm(), q);
    }
    const int m = std::min(k, n - 1);
    std::partial_sort(by_distance.begin(), by_distance.begin() + m, by_distance.end());
    for (int i = 0; i < m; ++i) lists[p].push_back(by_distance[i].second);
  }
  return lists;
}

// 2-opt on the closed tour, priced as the tour's legs plus its corners.
class TwoOpt {
 public:
  TwoOpt(const std::vector<sim::Vec2>& points, std::vector<int>& tour, double turn_metres)
      : points_(points), tour_(tour), n_(static_cast<int>(tour.size())), turn_(turn_metres),
        pos_(tour.size()) {
    for (int i = 0; i < n_; ++i) pos_[tour_[i]] = i;
  }

  // One pass over every point and its neighbours; true if a move was taken.
  bool pass(const std::vector<std::vector<int>>& neighbours) {
    bool improved = false;
    for (int a = 0; a < n_; ++a) {
      for (int c : neighbours[a]) {
        // New edge a - c, with either a's successor and c's (reverse from a+1 to c), or
        // a's predecessor and c's (reverse from a to c-1).
        const int i = pos_[a], j = pos_[c];
        if (try_reverse(wrap(i + 1), j) || try_reverse(i, wrap(j - 1))) improved = true;
      }
    }
    return improved;
  }

 private:
  int wrap(int i) const { return ((i % n_) + n_) % n_; }
  const sim::Vec2& at(int i) const { return points_[tour_[wrap(i)]]; }
  // Legs b-c plus the corners at b and c of the chain a, b, c, d (positions).
  double chain(int a, int b, int c, int d) const {
    return (at(c) - at(b)).norm() + corner(at(a), at(b), at(c), turn_) +
           corner(at(b), at(c), at(d), turn_);
  }

  // Reverses the run of positions s..e (cyclic) if that makes the tour cheaper. The corners
  // inside the run keep their angles; the legs into and out of it and the corners at its
  // two ends and just outside them change.
  bool try_reverse(int s, int e) {
    const int m = wrap(e - s) + 1;  // the run's length
    if (m < 2 || m > n_ - 2) return false;
    if (m > n_ / 2) {  // the same cycle: reverse the shorter complement
      const int next_s = wrap(e + 1);
      e = wrap(s - 1);
      s = next_s;
    }
    const double before = chain(s - 2, s - 1, s, s + 1) + chain(e - 1, e, e + 1, e + 2);
    const double after = chain2(s, e);
    if (after >= before - 1e-9) return false;
    for (int i = s, j = e, k = 0, len = wrap(e - s) + 1; k < len / 2; ++k) {
      std::swap(tour_[wrap(i)], tour_[wrap(j)]);
      pos_[tour_[wrap(i)]] = wrap(i);
      pos_[tour_[wrap(j)]] = wrap(j);
      i = wrap(i + 1);
      j = wrap(j - 1);
    }
    return true;
  }
  // The same two chains after reversing s..e: s-2, s-1, e, e-1 and s+1, s, e+1, e+2.
  double chain2(int s, int e) const {
    const sim::Vec2 &p2 = at(s - 2), &p1 = at(s - 1), &ps = at(s), &ps1 = at(s + 1),
                    &pe = at(e), &pe1 = at(e - 1), &q1 = at(e + 1), &q2 = at(e + 2);
    return (pe - p1).norm() + corner(p2, p1, pe, turn_) + corner(p1, pe, pe1, turn_) +
           (q1 - ps).norm() + corner(ps1, ps, q1, turn_) + corner(ps, q1, q2, turn_);
  }

  const std::vector<sim::Vec2>& points_;
  std::vector<int>& tour_;
  int n_;
  double turn_;
  std::vector<int> pos_;  // point -> its position in the tour
};

// The split's data on one open path: approach[v][k] the cost of reaching the path's k-th
// point from vehicle v's pose; forward[k] the metres of the path flown from its start to
// its k-th point, backward[k] of the reversed path flown from its end back to point k,
// counted from point 0: a piece i..j costs forward[j] - forward[i] flown from i, and
// backward[j] - backward[i] flown from j. The first leg of a piece is priced with the
// path's heading, not the approach's: pricing it as flown (a cost evaluation per vehicle,
// point and direction) made the start at 1,000 x 100 2 % better for 3 times the
// construction's time (docs/CCS.md, "A giant route construction").
struct SplitCosts {
  std::vector<std::vector<double>> approach;
  std::vector<double> forward, backward;
};

struct Piece {
  int vehicle, first, last;
  bool reversed;
};

// Can the path be cut into pieces of at most T seconds each, one per vehicle?
//
// Why a greedy check: the exact question (cut positions and a distinct vehicle per piece,
// every piece within T) is a matching whose intervals depend on where each piece starts,
// too large to search at 1,000 points x 100 vehicles in a cycle's budget. The check sweeps
// the path from its start; at each piece's first point it picks, among the unused vehicles
// that can fly a piece from there within T (forward from it, or backward from a later
// point), either the one whose usefulness ends first (the last point it can reach within
// T lies earliest: earliest deadline first, which is exact for matching points to
// intervals, and keeps the vehicles that can serve later points) or the one that reaches
// farthest, and lets it take the longest piece it can. Neither rule is exact, so both run
// and the split with the least estimated makespan either finds is kept.
class SplitCheck {
 public:
  SplitCheck(const Problem& problem, const SplitCosts& costs)
      : problem_(problem), costs_(costs),
        n_(static_cast<int>(costs.forward.size())),
        vehicles_(static_cast<int>(problem.agents.size())) {}

  std::optional<std::vector<Piece>> pieces(double T, bool earliest_deadline) const {
    std::vector<int> last_use(vehicles_, -1);
    for (int v = 0; v < vehicles_; ++v) {
      const double budget = T * problem_.agents[v].speed;
      for (int k = n_ - 1; k >= 0; --k) {
        if (costs_.approach[v][k] <= budget) {
          last_use[v] = k;
          break;
        }
      }
    }
    std::vector<bool> used(vehicles_, false);
    std::vector<Piece> pieces;
    for (int i = 0; i < n_;) {
      int best = -1, best_reach = -1;
      bool best_reversed = false;
      for (int v = 0; v < vehicles_; ++v) {
        if (used[v] || last_use[v] < i) continue;
        const double budget = T * problem_.agents[v].speed;
        int reach = -1;
        bool reversed = false;
        if (costs_.approach[v][i] <= budget) {  // forward from i: as far as the budget goes
          const double limit = budget - costs_.approach[v][i] + costs_.forward[i];
          reach = static_cast<int>(std::upper_bound(costs_.forward.begin() + i,
                                                    costs_.forward.end(), limit) -
                                   costs_.forward.begin()) - 1;
        }
        for (int j = i; j < n_ && costs_.backward[j] - costs_.backward[i] <= budget; ++j) {
          if (j > reach &&
              costs_.approach[v][j] + costs_.backward[j] - costs_.backward[i] <= budget) {
            reach = j;
            reversed = true;
          }
        }
        if (reach < i) continue;
        const bool take =
            best < 0 ||
            (earliest_deadline
                 ? last_use[v] < last_use[best] ||
                       (last_use[v] == last_use[best] && reach > best_reach)
                 : reach > best_reach ||
                       (reach == best_reach && last_use[v] < last_use[best]));
        if (take) {
          best = v;
          best_reach = reach;
          best_reversed = reversed;
        }
      }
      if (best < 0) return std::nullopt;
      used[best] = true;
      pieces.push_back({best, i, best_reach, best_reversed});
      i = best_reach + 1;
    }
    return pieces;
  }

  // The estimated makespan of these pieces (seconds).
  double makespan(const std::vector<Piece>& pieces) const {
    double worst = 0;
    for (const Piece& p : pieces) {
      const double metres =
          p.reversed ? costs_.approach[p.vehicle][p.last] + costs_.backward[p.last] -
                           costs_.backward[p.first]
                     : costs_.approach[p.vehicle][p.first] + costs_.forward[p.last] -
                           costs_.forward[p.first];
      worst = std::max(worst, metres / problem_.agents[p.vehicle].speed);
    }
    return worst;
  }

 private:
  const Problem& problem_;
  const SplitCosts& costs_;
  int n_, vehicles_;
};

// The path's legs flown once each way by `agent` (SplitCosts::forward and backward).
void chain_costs(const Problem& problem, const CostModel& model, const std::vector<int>& path,
                 SplitCosts& costs, std::int64_t& evaluations) {
  const int n = static_cast<int>(path.size());
  const Agent& agent = problem.agents.front();
  auto point = [&](int k) { return problem.tasks[path[k]].geometry.points.front(); };
  auto heading = [&](int from, int to) {
    const sim::Vec2 d = point(to) - point(from);
    return std::atan2(d.y(), d.x());
  };
  costs.forward.assign(n, 0);
  costs.backward.assign(n, 0);
  if (n < 2) return;
  sim::Pose pose{point(0), heading(0, 1)};
  for (int k = 1; k < n; ++k) {
    const StepCost s = model.append(agent, pose, problem.tasks[path[k]].geometry);
    costs.forward[k] = costs.forward[k - 1] + s.cost;
    pose = s.end;
  }
  std::vector<double> legs(n, 0);  // legs[k]: from point k to point k - 1, flown backward
  pose = sim::Pose{point(n - 1), heading(n - 1, n - 2)};
  for (int k = n - 1; k >= 1; --k) {
    const StepCost s = model.append(agent, pose, problem.tasks[path[k - 1]].geometry);
    legs[k] = s.cost;
    pose = s.end;
  }
  for (int k = 1; k < n; ++k) costs.backward[k] = costs.backward[k - 1] + legs[k];
  evaluations += 2 * (n - 1);
}

bool all_visit_points(const Problem& problem) {
  return std::all_of(problem.tasks.begin(), problem.tasks.end(), [](const Task& t) {
    return t.geometry.kind == ir::PrimitiveKind::VisitPoint && !t.geometry.points.empty();
  });
}

// The split of `path` with the approaches of every vehicle to every task given.
std::optional<RouteSplit> split_with(const Problem& problem, const CostModel& model,
                                     const std::vector<int>& path,
                                     const std::vector<std::vector<double>>& task_approach,
                                     const GiantRouteOptions& options,
                                     std::int64_t& evaluations) {
  const int n = static_cast<int>(path.size());
  const int vehicles = static_cast<int>(problem.agents.size());
  SplitCosts costs;
  chain_costs(problem, model, path, costs, evaluations);
  costs.approach.assign(vehicles, std::vector<double>(n));
  for (int v = 0; v < vehicles; ++v) {
    for (int k = 0; k < n; ++k) costs.approach[v][k] = task_approach[v][path[k]];
  }
  const SplitCheck check(problem, costs);
  double slowest = std::numeric_limits<double>::infinity();
  for (const Agent& a : problem.agents) slowest = std::min(slowest, a.speed);
  // T = every approach and the whole path in either direction: one vehicle can fly it all.
  double longest_approach = 0;
  for (const std::vector<double>& row : costs.approach) {
    for (double c : row) longest_approach = std::max(longest_approach, c);
  }
  const double everything =
      (longest_approach + std::max(costs.forward.back(), costs.backward.back())) / slowest;
  std::optional<std::vector<Piece>> best;
  double best_makespan = std::numeric_limits<double>::infinity();
  for (const bool earliest_deadline : {true, false}) {
    double lo = 0, hi = everything;
    for (int step = 0; step < std::max(1, options.bisection_steps); ++step) {
      const double T = step == 0 ? hi : (lo + hi) / 2;
      if (std::optional<std::vector<Piece>> pieces = check.pieces(T, earliest_deadline)) {
        const double makespan = check.makespan(*pieces);
        if (makespan < best_makespan) {
          best_makespan = makespan;
          best = std::move(pieces);
        }
        hi = std::min(T, makespan);
      } else {
        lo = T;
      }
    }
  }
  if (!best) return std::nullopt;
  RouteSplit split{TaskOrders(vehicles), best_makespan};
  for (const Piece& p : *best) {
    std::vector<int>& order = split.orders[p.vehicle];
    for (int k = p.first; k <= p.last; ++k) order.push_back(path[k]);
    if (p.reversed) std::reverse(order.begin(), order.end());
  }
  return split;
}

// Every vehicle's cost of reaching every task from its pose.
std::vector<std::vector<double>> approaches(const Problem& problem, const CostModel& model,
                                            std::int64_t& evaluations) {
  std::vector<std::vector<double>> cost(problem.agents.size(),
                                        std::vector<double>(problem.tasks.size()));
  for (std::size_t v = 0; v < problem.agents.size(); ++v) {
    for (std::size_t t = 0; t < problem.tasks.size(); ++t) {
      cost[v][t] = model.append(problem.agents[v], problem.agents[v].pose,
                                problem.tasks[t].geometry).cost;
    }
  }
  evaluations += static_cast<std::int64_t>(problem.agents.size() * problem.tasks.size());
  return cost;
}

}  // namespace

std::vector<int> giant_tour(const std::vector<sim::Vec2>& points, double turn_radius,
                            const GiantRouteOptions& options) {
  std::vector<int> tour = nearest_neighbour_tour(points);
  if (tour.size() < 5) return tour;  // a 2-opt move needs two legs outside the run
  const std::vector<std::vector<int>> neighbours =
      neighbour_lists(points, std::max(1, options.neighbours));
  TwoOpt two_opt(points, tour, options.turn_weight * turn_radius);
  for (int pass = 0; pass < options.max_passes && two_opt.pass(neighbours); ++pass) {
  }
  return tour;
}

std::optional<RouteSplit> split_route(const Problem& problem, const CostModel& model,
                                      const std::vector<int>& path,
                                      const GiantRouteOptions& options,
                                      std::int64_t* evaluations) {
  if (problem.agents.empty() || path.empty() || !all_visit_points(problem)) return std::nullopt;
  std::int64_t local = 0;
  std::int64_t& count = evaluations ? *evaluations : local;
  return split_with(problem, model, path, approaches(problem, model, count), options, count);
}

std::optional<TaskOrders> giant_route_construct(const Problem& problem, const CostModel& model,
                                                const GiantRouteOptions& options,
                                                std::int64_t* evaluations) {
  if (problem.agents.empty() || !all_visit_points(problem)) return std::nullopt;
  const int n = static_cast<int>(problem.tasks.size());
  if (n == 0) return TaskOrders(problem.agents.size());
  std::vector<sim::Vec2> points;
  for (const Task& t : problem.tasks) points.push_back(t.geometry.points.front());
  const double radius = problem.agents.front().turn_radius;
  std::vector<int> tour;
  if (options.through_vehicles) {
    std::vector<sim::Vec2> stops = points;
    for (const Agent& a : problem.agents) stops.push_back(a.pose.position);
    for (int k : giant_tour(stops, radius, options)) {
      if (k < n) tour.push_back(k);
    }
  } else {
    tour = giant_tour(points, radius, options);
  }
  // Open the tour after its dearest edge (leg and the corners at its ends), where a cut
  // saves the most, and at rotations - 1 more places evenly spaced from there.
  int dearest = 0;
  double dearest_cost = -1;
  for (int k = 0; k < n; ++k) {
    const sim::Vec2& a = points[tour[(k + n - 1) % n]];
    const sim::Vec2& b = points[tour[k]];
    const sim::Vec2& c = points[tour[(k + 1) % n]];
    const sim::Vec2& d = points[tour[(k + 2) % n]];
    const double cost = (c - b).norm() + options.turn_weight * radius *
                                             (corner(a, b, c, 1) + corner(b, c, d, 1));
    if (cost > dearest_cost) {
      dearest_cost = cost;
      dearest = k;
    }
  }
  std::int64_t local = 0;
  std::int64_t& count = evaluations ? *evaluations : local;
  const std::vector<std::vector<double>> task_approach = approaches(problem, model, count);
  std::optional<RouteSplit> best;
  const int rotations = std::clamp(options.rotations, 1, n);
  std::vector<int> path(n);
  for (int r = 0; r < rotations; ++r) {
    const int first = (dearest + 1 + r * n / rotations) % n;
    for (int k = 0; k < n; ++k) path[k] = tour[(first + k) % n];
    std::optional<RouteSplit> split =
        split_with(problem, model, path, task_approach, options, count);
    if (!split) continue;
    // Kept by its cost as flown (the estimate's first legs fly the path's heading).
    split->estimated_makespan = objective(cost_orders(problem, model, split->orders)).makespan;
    count += n;
    if (!best || split->estimated_makespan < best->estimated_makespan) best = std::move(split);
  }
  if (!best) return std::nullopt;
  return std::move(best->orders);
}

}  // namespace csl::ccs
