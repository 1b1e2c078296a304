// The local search's state: set-up, costs, and taking a candidate (local_search_state.h).
#include "sim/ccs/local_search_state.h"

#include <algorithm>

namespace csl::ccs::local_search_internal {

LocalSearch::LocalSearch(const Problem& problem, const CostModel& model,
                         const std::vector<int>& pinned, const LocalSearchOptions& options,
                         const Deadline& deadline, LocalSearchStats& stats)
    : problem_(problem), model_(model), options_(options), stats_(stats),
      agents_(static_cast<int>(problem.agents.size())), deadline_(deadline) {
  tasks_ = static_cast<int>(problem.tasks.size());
  // Auto is resolved before the search (local_search.cpp, resolved).
  longest_plans_ = options.tie_break == LocalSearchOptions::TieBreak::LongestPlans;
  bool all_points = true;
  for (const Task& t : problem.tasks) {
    all_points = all_points && t.geometry.kind == ir::PrimitiveKind::VisitPoint &&
                 !t.geometry.points.empty();
  }
  if (all_points) {
    for (const Task& t : problem.tasks) points_.push_back(t.geometry.points.front());
    if (tasks_ > options.candidate_list_above && options.neighbours > 0) {
      near_.assign(static_cast<std::size_t>(tasks_) * tasks_, 0);
      std::vector<int> order(tasks_);
      std::vector<double> from_i(tasks_);  // leg_bound(i, j), computed once per pair
      for (int i = 0; i < tasks_; ++i) {
        for (int j = 0; j < tasks_; ++j) {
          order[j] = j;
          from_i[j] = leg_bound(i, j);
        }
        const int k = std::min(options.neighbours + 1, tasks_);
        std::partial_sort(order.begin(), order.begin() + k, order.end(),
                          [&](int x, int y) { return from_i[x] < from_i[y]; });
        for (int m = 0; m < k; ++m) {
          near_[static_cast<std::size_t>(i) * tasks_ + order[m]] = 1;
          near_[static_cast<std::size_t>(order[m]) * tasks_ + i] = 1;  // symmetric
        }
      }
      near_list_.resize(tasks_);
      for (int i = 0; i < tasks_; ++i) {
        for (int j = 0; j < tasks_; ++j) {
          if (near(i, j)) near_list_[i].push_back(j);
        }
      }
    }
  }
  pinned_.assign(agents_, 0);
  for (int a = 0; a < agents_ && a < static_cast<int>(pinned.size()); ++a) {
    pinned_[a] = std::max(0, pinned[a]);
  }
  // Lines and sweeps (issue 15 item 3, the mixed workload): a step after a step costs at
  // least the straight line from where the one can end to where the other can start,
  // plus the other's least execution, under either model. Also with pinned steps (until
  // 2026-12-16 not, and with a vehicle flying a line or sweep every candidate was costed
  // in full): a pinned step's cost is fixed (a started step's rest can be below its
  // task's execution), but no bound reaches into or out of one: a candidate changes a
  // plan only after its pinned steps and is bounded from the exact pose there (the
  // straight-leg sums that span whole plans are read only when every task is a point).
  if (!all_points) {
    for (const Task& t : problem.tasks) ends_.push_back(travel_task_ends(t.geometry));
  }
}

void LocalSearch::reset(const TaskOrders& orders) {
  const bool first = values_.empty();
  orders_ = orders;
  orders_.resize(agents_);
  where_.assign(tasks_, {-1, 0});
  legs_.assign(agents_, {});
  reach_.assign(agents_, {});
  values_.assign(agents_, {});
  poses_.assign(agents_, {});
  cumulative_.assign(agents_, {});
  changed_.assign(agents_, 0);
  scan_.assign(agents_, 0);
  empty_.assign(agents_, 0);
  empty_plans_ = 0;
  for (int a = 0; a < agents_; ++a) {
    pinned_[a] = std::min<int>(pinned_[a], static_cast<int>(orders_[a].size()));
    rebuild(a);
  }
  if (first) {  // the tie-break's scale, fixed for the whole search so that ranks compare
    double makespan = 0;
    for (const PlanValue& v : values_) makespan = std::max(makespan, v.time);
    tie_scale_ = makespan > 0 ? 1 / makespan : 1;
    dirty_ = true;
  }
}

void LocalSearch::rebuild(int a) {
  dirty_ = true;
  changed_[a] = 1;
  const Agent& agent = problem_.agents[a];
  poses_[a].assign(1, agent.pose);
  cumulative_[a].assign(1, 0.0);
  values_[a] = cost_from(a, orders_[a], 0, true);
  for (int k = 0; k < size(a); ++k) where_[orders_[a][k]] = {a, k};
  const std::uint8_t empty = orders_[a].empty() ? 1 : 0;
  empty_plans_ += empty - empty_[a];
  empty_[a] = empty;
  legs_[a].assign(size(a) + 1, 0.0);
  for (int k = 2; k <= size(a); ++k) {
    legs_[a][k] = legs_[a][k - 1] + leg_bound(orders_[a][k - 2], orders_[a][k - 1]);
  }
  if (points_.empty()) return;
  const int n = size(a);
  PlanReach& reach = reach_[a];
  reach.low = reach.high = poses_[a][pinned_[a]].position;
  reach.least_split = kInfinityMetres;
  for (int i = pinned_[a]; i <= n; ++i) {
    const sim::Vec2& at = poses_[a][i].position;
    reach.low = reach.low.cwiseMin(at);
    reach.high = reach.high.cwiseMax(at);
    if (i < n) {
      reach.low = reach.low.cwiseMin(points_[orders_[a][i]]);
      reach.high = reach.high.cwiseMax(points_[orders_[a][i]]);
    }
    const double tail = i < n ? legs_[a][n] - legs_[a][i + 1] : 0.0;
    reach.least_split = std::min(reach.least_split, cumulative_[a][i] + tail);
  }
}

bool LocalSearch::hopeless_pair(int a, int b) const {
  if (points_.empty()) return false;
  const PlanReach& ra = reach_[a];
  const PlanReach& rb = reach_[b];
  // The distance between the boxes: every new leg (from a kept head's end in one plan to
  // a moved tail's first point of the other) is at least as long.
  const sim::Vec2 gap = (rb.low - ra.high).cwiseMax(ra.low - rb.high).cwiseMax(0.0);
  // Both new plans' bounds together (at least one new leg: the exchange of two empty
  // tails is never offered), less line's margin, which also covers the sums' rounding.
  const double metres = (ra.least_split + rb.least_split + gap.norm()) * (1 - 1e-9);
  const double sa = problem_.agents[a].speed, sb = problem_.agents[b].speed;
  const Objective now = current();
  // The later of the two new plans ends no sooner than the sum over both speeds.
  if (metres / (sa + sb) > now.makespan * (1 + kObjectiveEpsilon)) return true;
  if (longest_other(a, b) < now.makespan * (1 - kObjectiveEpsilon)) return false;
  if (longest_plans_) {
    // The tie-break's terms are convex and rising: least with both plans at the same time,
    // which is at least the sum over the faster speed, halved.
    const double even = metres / (2 * std::max(sa, sb));
    const double tie = ranked().total_cost;
    return tie - pair_term_now(a, b) + pair_term(b, even, even) >= tie * (1 - kObjectiveEpsilon);
  }
  const double rest = now.total_cost - values_[a].cost - values_[b].cost;
  return rest + metres >= now.total_cost * (1 - kObjectiveEpsilon);
}

std::pair<double, double> LocalSearch::cut_bounds(int a, int i, int b) const {
  const int n = size(a);
  double metres_b = cumulative_[b][pinned_[b]];
  if (i < n) {
    const PlanReach& rb = reach_[b];
    const sim::Vec2& first = points_[orders_[a][i]];
    const sim::Vec2 gap = (rb.low - first).cwiseMax(first - rb.high).cwiseMax(0.0);
    metres_b += gap.norm() + (legs_[a][n] - legs_[a][i + 1]);
  }
  // Less line's margin, which also covers the sums' rounding (as in hopeless_pair).
  return {cumulative_[a][i] * (1 - 1e-9), metres_b * (1 - 1e-9)};
}

template <class Stop>
PlanValue LocalSearch::cost_steps(int plan, const std::vector<int>& order, int first,
                                  bool record, Stop&& stop) {
  if (ends_after_kept_step(order, first)) return PlanValue{0, 0, false};
  const Agent& agent = problem_.agents[plan];
  sim::Pose at = poses_[plan][first];
  double cost = cumulative_[plan][first];
  const int n = static_cast<int>(order.size());
  for (int k = first; k < n; ++k) {
    const Task& task = problem_.tasks[order[k]];
    if (k + 1 < n && never_ends(task.geometry.kind)) return PlanValue{0, 0, false};
    const StepCost c = model_.append(agent, at, task.geometry);
    ++stats_.evaluations;
    cost += c.cost;
    at = c.end;
    if (record) {
      poses_[plan].push_back(at);
      cumulative_[plan].push_back(cost);
    }
    if (k + 1 < n && stop(k, cost)) return PlanValue{0, 0, false};
  }
  return PlanValue{cost / agent.speed, cost, true};
}

PlanValue LocalSearch::cost_from(int a, const std::vector<int>& order, int first,
                                 bool record) {
  return cost_steps(a, order, first, record, [](int, double) { return false; });
}

PlanValue LocalSearch::cost_while_hopeful(int plan, const std::vector<int>& order, int first,
                                          int a, double lb_a, int b, double lb_b) {
  const int n = static_cast<int>(order.size());
  rest_bound_.assign(n + 1, 0.0);  // [k]: the straight legs of steps k + 1 .. n - 1
  for (int k = n - 2; k >= first; --k) {
    rest_bound_[k] = rest_bound_[k + 1] + leg_bound(order[k], order[k + 1]);
  }
  const HopelessTest hopeless_now = hopeless_test(a, b);
  return cost_steps(plan, order, first, false, [&](int k, double cost) {
    const double bound = cost + rest_bound_[k];
    return plan == a ? hopeless_now(bound, lb_b) : hopeless_now(lb_a, bound);
  });
}

Objective LocalSearch::objective_of(const std::vector<PlanValue>& values, int a,
                                    const PlanValue& va, int b, const PlanValue& vb) const {
  Objective o;
  for (int i = 0; i < agents_; ++i) {
    const PlanValue& v = i == a ? va : i == b ? vb : values[i];
    o.makespan = std::max(o.makespan, v.time);
    o.total_cost += v.cost;
  }
  return o;
}

LocalSearch::HopelessTest LocalSearch::hopeless_test(int a, int b) const {
  refresh();
  const Objective& now = cached_;
  HopelessTest test;
  test.speed_a_ = problem_.agents[a].speed;
  test.has_b_ = b >= 0;
  if (b >= 0) test.speed_b_ = problem_.agents[b].speed;
  test.others_ = longest_other(a, b);
  test.limit_ = now.makespan * (1 + kObjectiveEpsilon);
  test.tie_decides_ = !(test.others_ < now.makespan * (1 - kObjectiveEpsilon));
  if (!test.tie_decides_) return test;  // the rest is not read
  test.longest_plans_ = longest_plans_;
  if (longest_plans_) {
    test.tie_scale_ = tie_scale_;
    test.tie_rest_ = tie_sum_ - pair_term_now(a, b);
    test.tie_floor_ = tie_sum_ * (1 - kObjectiveEpsilon);
  } else {
    test.rest_ = now.total_cost - values_[a].cost - (b >= 0 ? values_[b].cost : 0);
    test.total_floor_ = now.total_cost * (1 - kObjectiveEpsilon);
  }
  return test;
}

double LocalSearch::cost_bound(int a, const std::vector<int>& order, int first) const {
  double bound = cumulative_[a][first];
  const int n = static_cast<int>(order.size());
  if (first < n) {
    bound += points_.empty()
                 ? model_.lower_bound(problem_.agents[a], poses_[a][first],
                                      problem_.tasks[order[first]].geometry)
                 : line(poses_[a][first].position, points_[order[first]]);
  }
  for (int k = first + 1; k < n; ++k) bound += leg_bound(order[k - 1], order[k]);
  return bound;
}

bool LocalSearch::offer(int a, std::vector<int>& order_a, int first_a, int b,
                        std::vector<int>& order_b, int first_b) {
  const Objective now = current();
  const double limit = now.makespan * (1 + kObjectiveEpsilon);
  const double others = longest_other(a, b);  // makespan of the plans the move leaves alone
  const double lb_a = cost_bound(a, order_a, first_a);
  const double lb_b = b >= 0 ? cost_bound(b, order_b, first_b) : 0;
  if (hopeless(a, lb_a, b, lb_b)) return false;
  const double rest = now.total_cost - values_[a].cost - (b >= 0 ? values_[b].cost : 0);
  const PlanValue va = options_.early_exit ? cost_while_hopeful(a, order_a, first_a, a, lb_a, b, lb_b)
                                   : cost_from(a, order_a, first_a);
  if (!va.valid || va.time > limit) return false;
  PlanValue vb;
  if (b >= 0) {
    vb = options_.early_exit ? cost_while_hopeful(b, order_b, first_b, a, va.cost, b, lb_b)
                     : cost_from(b, order_b, first_b);
    if (!vb.valid || vb.time > limit) return false;
  }
  const double makespan = std::max({others, va.time, b >= 0 ? vb.time : 0.0});
  if (longest_plans_) {
    const double tie = ranked().total_cost - pair_term_now(a, b) + pair_term(b, va.time, vb.time);
    if (!better(Objective{makespan, tie}, ranked())) {
      return false;
    }
  } else if (!better(Objective{makespan, rest + va.cost + (b >= 0 ? vb.cost : 0.0)}, now)) {
    return false;
  }
  orders_[a].swap(order_a);
  rebuild(a);
  if (b >= 0) {
    orders_[b].swap(order_b);
    rebuild(b);
  }
  ++stats_.moves;
  return true;
}

}  // namespace csl::ccs::local_search_internal
