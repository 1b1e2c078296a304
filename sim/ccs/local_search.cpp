#include "sim/ccs/local_search.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <limits>
#include <optional>
#include <random>
#include <utility>

#include "sim/ccs/construction.h"
#include "sim/ccs/fleet_optimum.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/local_search_prepared_model.h"
#include "sim/ccs/lower_bound.h"

namespace csl::ccs {
namespace {

// The time budget (LocalSearchOptions::time_budget_seconds): when it started and on which
// clock, the wall clock (steady) or this thread's CPU time.
class Deadline {
 public:
  explicit Deadline(const LocalSearchOptions& options)
      : cpu_(options.time_budget_cpu),
        end_(options.time_budget_seconds > 0 ? now() + options.time_budget_seconds
                                             : std::numeric_limits<double>::infinity()) {}
  [[nodiscard]] bool set() const { return end_ < std::numeric_limits<double>::infinity(); }
  [[nodiscard]] bool passed() const { return set() && now() >= end_; }

 private:
  [[nodiscard]] double now() const {
    if (cpu_) {
      timespec t{};
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
      return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  bool cpu_;
  double end_;
};

struct PlanValue {
  double time = 0;  // seconds
  double cost = 0;  // metres
  bool valid = true;
};

// One descent state: the current task orders, their values, and per plan the poses and
// cumulative costs after each step, so a candidate is costed from its first changed step.
class Search {
 public:
  Search(const Problem& problem, const CostModel& model, const std::vector<int>& pinned,
         const LocalSearchOptions& options, const Deadline& deadline,
         LocalSearchStats& stats)
      : problem_(problem), model_(model), options_(options), stats_(stats),
        agents_(static_cast<int>(problem.agents.size())), deadline_(deadline) {
    tasks_ = static_cast<int>(problem.tasks.size());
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
        for (int i = 0; i < tasks_; ++i) {
          for (int j = 0; j < tasks_; ++j) order[j] = j;
          const int k = std::min(options.neighbours + 1, tasks_);
          std::partial_sort(order.begin(), order.begin() + k, order.end(), [&](int x, int y) {
            return leg_bound(i, x) < leg_bound(i, y);
          });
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
    // plus the other's least execution, under either model. Not with pinned steps, whose
    // costs are fixed (a started step's rest can be below its task's execution).
    if (!all_points && std::all_of(pinned_.begin(), pinned_.end(), [](int p) { return p == 0; })) {
      for (const Task& t : problem.tasks) ends_.push_back(travel_task_ends(t.geometry));
    }
  }

  void reset(const TaskOrders& orders) {
    orders_ = orders;
    orders_.resize(agents_);
    where_.assign(tasks_, {-1, 0});
    legs_.assign(agents_, {});
    values_.assign(agents_, {});
    poses_.assign(agents_, {});
    cumulative_.assign(agents_, {});
    for (int a = 0; a < agents_; ++a) {
      pinned_[a] = std::min<int>(pinned_[a], static_cast<int>(orders_[a].size()));
      rebuild(a);
    }
  }

  [[nodiscard]] const TaskOrders& orders() const { return orders_; }
  [[nodiscard]] Objective current() const {
    refresh();
    return cached_;
  }
  // Out of evaluations (checked between passes and kicks, so a pass that started within
  // the budget ends), or out of time.
  [[nodiscard]] bool exhausted() const {
    return stats_.evaluations >= options_.max_evaluations || out_of_time();
  }
  // Past the deadline, reading the clock at most every kTimeCheckEvaluations evaluations;
  // also checked inside the passes, so the search stops within a few checks of it.
  [[nodiscard]] bool out_of_time() const {
    if (stats_.out_of_time || !deadline_.set()) return stats_.out_of_time;
    if (stats_.evaluations >= next_clock_check_) {
      next_clock_check_ = stats_.evaluations + kTimeCheckEvaluations;
      stats_.out_of_time = deadline_.passed();
    }
    return stats_.out_of_time;
  }

  // Repeats passes over every neighbourhood until none improves. Above
  // candidate_list_above tasks, each pass starts with the moves of the longest plan.
  void descend() {
    const bool large = tasks_ > options_.candidate_list_above;
    for (int pass = 0; pass < options_.max_passes && !exhausted(); ++pass) {
      ++stats_.passes;
      bool improved = large && longest_plan_moves();
      improved = segment_moves() || improved;
      improved = swaps() || improved;
      improved = two_opt() || improved;
      improved = tail_exchanges() || improved;
      if (!improved) break;
    }
  }

  // A perturbation: `moves` random runs of 1..2 steps, each taken from a plan (the longest
  // one first) to a random position of another plan. The generator has a fixed seed, so
  // the search stays deterministic. False if there is nothing to move.
  bool kick(std::mt19937& rng, int moves) {
    bool moved = false;
    for (int m = 0; m < moves; ++m) {
      int from = -1;
      for (int a = 0; a < agents_; ++a) {
        if (movable(a) > 0 && (from < 0 || values_[a].time > values_[from].time)) from = a;
      }
      if (from < 0 || agents_ < 2) return moved;
      if (m > 0) {  // later moves take from any plan with something to move
        std::vector<int> candidates;
        for (int a = 0; a < agents_; ++a) if (movable(a) > 0) candidates.push_back(a);
        from = candidates[rng() % candidates.size()];
      }
      int to = static_cast<int>(rng() % (agents_ - 1));
      if (to >= from) ++to;
      const int n = movable(from);
      const int length = std::min<int>(n, 1 + static_cast<int>(rng() % 2));
      const int start = pinned_[from] + static_cast<int>(rng() % (n - length + 1));
      std::vector<int>& source = orders_[from];
      std::vector<int> segment(source.begin() + start, source.begin() + start + length);
      source.erase(source.begin() + start, source.begin() + start + length);
      std::vector<int>& target = orders_[to];
      const int slots = static_cast<int>(target.size()) - pinned_[to] + 1;
      const int at = pinned_[to] + static_cast<int>(rng() % slots);
      target.insert(target.begin() + at, segment.begin(), segment.end());
      rebuild(from);
      rebuild(to);
      moved = true;
    }
    return moved;
  }

 private:
  [[nodiscard]] int size(int a) const { return static_cast<int>(orders_[a].size()); }
  [[nodiscard]] int movable(int a) const { return size(a) - pinned_[a]; }

  // The objective and the three longest plans, recomputed (O(A)) only after a plan
  // changed, so that a candidate is judged in O(1) plus its own plans, whatever the fleet.
  void refresh() const {
    if (!dirty_) return;
    cached_ = objective_of(values_, -1, {}, -1, {});
    longest_.fill({-1, 0.0});
    for (int i = 0; i < agents_; ++i) {
      std::pair<int, double> entry{i, values_[i].time};
      for (auto& slot : longest_) {
        if (slot.first < 0 || entry.second > slot.second) std::swap(slot, entry);
        if (entry.first < 0) break;
      }
    }
    dirty_ = false;
  }
  // The makespan of the plans other than a and b (0 if none).
  [[nodiscard]] double longest_other(int a, int b) const {
    refresh();
    for (const auto& [i, time] : longest_) {
      if (i >= 0 && i != a && i != b) return time;
    }
    return 0;
  }

  void rebuild(int a) {
    dirty_ = true;
    const Agent& agent = problem_.agents[a];
    poses_[a].assign(1, agent.pose);
    cumulative_[a].assign(1, 0.0);
    values_[a] = cost_from(a, orders_[a], 0, true);
    for (int k = 0; k < size(a); ++k) where_[orders_[a][k]] = {a, k};
    legs_[a].assign(size(a) + 1, 0.0);
    for (int k = 2; k <= size(a); ++k) {
      legs_[a][k] = legs_[a][k - 1] + leg_bound(orders_[a][k - 2], orders_[a][k - 1]);
    }
  }

  // The value of `order` for agent a, reusing the current plan's first `first` steps.
  PlanValue cost_from(int a, const std::vector<int>& order, int first, bool record = false) {
    const Agent& agent = problem_.agents[a];
    sim::Pose at = poses_[a][first];
    double cost = cumulative_[a][first];
    const int n = static_cast<int>(order.size());
    for (int k = first; k < n; ++k) {
      const Task& task = problem_.tasks[order[k]];
      if (k + 1 < n && never_ends(task.geometry.kind)) return PlanValue{0, 0, false};
      const StepCost c = model_.append(agent, at, task.geometry);
      ++stats_.evaluations;
      cost += c.cost;
      at = c.end;
      if (record) {
        poses_[a].push_back(at);
        cumulative_[a].push_back(cost);
      }
    }
    return PlanValue{cost / agent.speed, cost, true};
  }

  [[nodiscard]] Objective objective_of(const std::vector<PlanValue>& values, int a,
                                       const PlanValue& va, int b, const PlanValue& vb) const {
    Objective o;
    for (int i = 0; i < agents_; ++i) {
      const PlanValue& v = i == a ? va : i == b ? vb : values[i];
      o.makespan = std::max(o.makespan, v.time);
      o.total_cost += v.cost;
    }
    return o;
  }

  // A lower bound of order's cost for agent a, exact over the first `first` steps: the
  // model's bound for the next step, then straight lines between consecutive visit points
  // (every model prices a path, never shorter than the straight line). When every task is
  // a visit point, the next step's bound is the straight line too, from the points kept
  // side by side (no virtual call, no task record to fetch: with a thousand tasks those
  // cache misses were a sixth of the search's time).
  double cost_bound(int a, const std::vector<int>& order, int first) const {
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

  // Without candidate lists every pair is near.
  [[nodiscard]] bool near(int a, int b) const {
    return near_.empty() || near_[static_cast<std::size_t>(a) * tasks_ + b] != 0;
  }
  // Position j of plan b is worth a segment from `first` to `last`: next to a near task.
  [[nodiscard]] bool near_position(int b, int j, int first, int last) const {
    if (near_.empty() || orders_[b].empty()) return true;
    return (j > 0 && near(orders_[b][j - 1], first)) ||
           (j < size(b) && near(orders_[b][j], last));
  }

  // Straight lines, less a margin for rounding; computed, not tabled: a T x T table is
  // 8 MB at 1,000 tasks, and computing them measured as fast as looking them up.
  [[nodiscard]] static double line(const sim::Vec2& from, const sim::Vec2& to) {
    return (to - from).norm() * (1 - 1e-9);
  }
  [[nodiscard]] double leg_bound(int from, int to) const {
    if (!points_.empty()) return line(points_[from], points_[to]);
    if (ends_.empty()) return 0;
    const TravelTaskEnds& f = ends_[from];
    const TravelTaskEnds& t = ends_[to];
    double least = f.exits.empty() || t.entries.empty() ? 0 : kInfinityMetres;
    for (const sim::Vec2& e : f.exits) {
      for (const sim::Vec2& g : t.entries) least = std::min(least, line(e, g));
    }
    return least + t.execution;
  }

  // Whether a candidate whose new plans for a and b (if b >= 0) cost at least lb_a and
  // lb_b metres cannot be better: a plan past the makespan, or the makespan held by a plan
  // the move leaves alone and the total cost not lower. Any lower bound gives the same
  // decisions as the exact costs (a candidate it rejects, they reject).
  [[nodiscard]] bool hopeless(int a, double lb_a, int b, double lb_b) const {
    const Objective now = current();
    const double limit = now.makespan * (1 + kObjectiveEpsilon);
    const double others = longest_other(a, b);
    const double lb_time = std::max({others, lb_a / problem_.agents[a].speed,
                                     b >= 0 ? lb_b / problem_.agents[b].speed : 0.0});
    if (lb_time > limit) return true;
    const double rest = now.total_cost - values_[a].cost - (b >= 0 ? values_[b].cost : 0);
    // The makespan cannot drop if a plan the move leaves alone already reaches it.
    return others >= now.makespan * (1 - kObjectiveEpsilon) &&
           rest + lb_a + lb_b >= now.total_cost * (1 - kObjectiveEpsilon);
  }

  // Takes the candidate (new orders for a and, if b >= 0, b) if strictly better. Bounds
  // first: most candidates are rejected without costing a single step.
  bool offer(int a, std::vector<int>& order_a, int first_a, int b, std::vector<int>& order_b,
             int first_b) {
    const Objective now = current();
    const double limit = now.makespan * (1 + kObjectiveEpsilon);
    const double others = longest_other(a, b);  // makespan of the plans the move leaves alone
    const double lb_a = cost_bound(a, order_a, first_a);
    const double lb_b = b >= 0 ? cost_bound(b, order_b, first_b) : 0;
    if (hopeless(a, lb_a, b, lb_b)) return false;
    const double rest = now.total_cost - values_[a].cost - (b >= 0 ? values_[b].cost : 0);
    const PlanValue va = cost_from(a, order_a, first_a);
    if (!va.valid || va.time > limit) return false;
    PlanValue vb;
    if (b >= 0) {
      vb = cost_from(b, order_b, first_b);
      if (!vb.valid || vb.time > limit) return false;
    }
    const Objective candidate{std::max({others, va.time, b >= 0 ? vb.time : 0.0}),
                              rest + va.cost + (b >= 0 ? vb.cost : 0.0)};
    if (!better(candidate, now)) return false;
    orders_[a].swap(order_a);
    rebuild(a);
    if (b >= 0) {
      orders_[b].swap(order_b);
      rebuild(b);
    }
    ++stats_.moves;
    return true;
  }

  // Moves that can shorten the longest plan, tried first on large instances: with many
  // vehicles only a move that touches the longest plan lowers the makespan, and a full
  // pass (tail exchanges alone are O(A^2 L^2) candidates) costs far more than these.
  // Repeated while one helps (the longest plan may then be another).
  bool longest_plan_moves() {
    bool any = false;
    while (!exhausted()) {
      refresh();
      const int a = longest_[0].first;
      if (a < 0 || !improve_plan(a)) break;
      any = true;
    }
    return any;
  }

  // The first improving move of plan a's: a segment of it moved (next to a near task, as
  // in segment_moves), a run of it reversed, a step of it swapped with a near step of
  // another plan, its tail exchanged with another plan's.
  bool improve_plan(int a) {
    for (int i = pinned_[a]; i < size(a) && !out_of_time(); ++i) {
      for (int length = 1; length <= options_.max_segment && i + length <= size(a); ++length) {
        for (int reversed = 0; reversed < (length > 1 ? 2 : 1); ++reversed) {
          if (move_segment(a, i, length, reversed == 1)) return true;
        }
      }
      for (int j = i + 2; j < size(a); ++j) {
        if (hopeless_reversal(a, i, j)) continue;
        candidate_a_ = orders_[a];
        std::reverse(candidate_a_.begin() + i, candidate_a_.begin() + j + 1);
        if (offer(a, candidate_a_, i, -1, candidate_b_, 0)) return true;
      }
    }
    for (int b = 0; b < agents_ && !out_of_time(); ++b) {
      if (b == a) continue;
      for (int i = pinned_[a]; i < size(a); ++i) {
        for (int j = pinned_[b]; j < size(b); ++j) {
          if (!near(orders_[a][i], orders_[b][j]) || hopeless_swap(a, i, b, j)) continue;
          candidate_a_ = orders_[a];
          candidate_b_ = orders_[b];
          std::swap(candidate_a_[i], candidate_b_[j]);
          if (offer(a, candidate_a_, i, b, candidate_b_, j)) return true;
        }
      }
      for (int i = pinned_[a]; i <= size(a); ++i) {
        for (int j = pinned_[b]; j <= size(b); ++j) {
          if (i == size(a) && j == size(b)) continue;
          if (exchange_tails(a, i, b, j)) return true;
        }
      }
    }
    return false;
  }

  // Plan a after step i takes plan b's tail after step j, and b takes a's.
  bool exchange_tails(int a, int i, int b, int j) {
    const std::vector<int>& oa = orders_[a];
    const std::vector<int>& ob = orders_[b];
    if (!points_.empty() && hopeless(a, tail_bound(a, i, b, j), b, tail_bound(b, j, a, i))) {
      return false;  // decided in O(1), before the candidates are built
    }
    candidate_a_.assign(oa.begin(), oa.begin() + i);
    candidate_a_.insert(candidate_a_.end(), ob.begin() + j, ob.end());
    candidate_b_.assign(ob.begin(), ob.begin() + j);
    candidate_b_.insert(candidate_b_.end(), oa.begin() + i, oa.end());
    return offer(a, candidate_a_, i, b, candidate_b_, j);
  }

  // Each neighbourhood scans all its moves once, taking every improving one as it goes
  // (the loop bounds are re-read, so a move that changes a plan's length is safe); it
  // returns whether it took any. Candidates are built in reused buffers.
  bool segment_moves() {
    bool any = false;
    for (int a = 0; a < agents_; ++a) {
      for (int i = pinned_[a]; i < size(a) && !out_of_time(); ++i) {
        for (int length = 1; length <= options_.max_segment && i + length <= size(a); ++length) {
          for (int reversed = 0; reversed < (length > 1 ? 2 : 1); ++reversed) {
            if (move_segment(a, i, length, reversed == 1)) any = true;
          }
        }
      }
    }
    return any;
  }

  bool move_segment(int a, int i, int length, bool reversed) {
    if (i + length > size(a)) return false;  // an earlier move shortened the plan
    const std::vector<int>& order = orders_[a];
    segment_.assign(order.begin() + i, order.begin() + i + length);
    if (reversed) std::reverse(segment_.begin(), segment_.end());
    rest_.assign(order.begin(), order.begin() + i);
    rest_.insert(rest_.end(), order.begin() + i + length, order.end());
    const int rest_size = static_cast<int>(rest_.size());
    // With candidate lists, the other plans' positions next to a near task are gathered
    // from the segment's near tasks (O(k) instead of testing all O(T) positions), sorted
    // by plan then position: the order of the full scan.
    const bool listed = !near_list_.empty();
    // With them, each position's bound in O(1) before a candidate is built: the bound of
    // a without the segment, and the straight legs inside the segment.
    double rest_bound = 0, segment_legs = 0;
    if (listed) {
      near_positions(a);
      rest_bound = cost_bound(a, rest_, i);
      for (int k = 1; k < length; ++k) segment_legs += leg_bound(segment_[k - 1], segment_[k]);
    }
    std::size_t next = 0;  // into positions_
    for (int b = 0; b < agents_; ++b) {
      if (b == a) {
        for (int j = pinned_[a]; j <= rest_size; ++j) {
          if (j == i && !reversed) continue;
          if (!near_empty_position(rest_, j)) continue;
          spliced(candidate_a_, rest_, j);
          if (offer(a, candidate_a_, std::min(i, j), -1, candidate_b_, 0)) return true;
        }
        continue;
      }
      if (listed) {
        for (; next < positions_.size() && positions_[next].first == b; ++next) {
          const int j = positions_[next].second;
          if (hopeless(a, rest_bound, b, insertion_bound(b, j, segment_legs))) continue;
          if (insert_segment(a, i, b, j)) return true;
        }
        continue;
      }
      for (int j = pinned_[b]; j <= size(b); ++j) {
        if (!near_position(b, j, segment_.front(), segment_.back())) continue;
        if (insert_segment(a, i, b, j)) return true;
      }
    }
    return false;
  }

  // cost_bound of plan b with segment_ (its inner legs: segment_legs) inserted before
  // position j, in O(1) from b's straight-leg sums (candidate lists imply visit points).
  [[nodiscard]] double insertion_bound(int b, int j, double segment_legs) const {
    const std::vector<int>& order = orders_[b];
    const int n = size(b);
    double bound = cumulative_[b][j] + line(poses_[b][j].position, points_[segment_.front()]) +
                   segment_legs;
    if (j < n) {
      bound += leg_bound(segment_.back(), order[j]) + legs_[b][n] - legs_[b][j + 1];
    }
    return bound;
  }

  // cost_bound of plan a's first i steps followed by plan b's tail from step j, in O(1)
  // from b's straight-leg sums (visit points only).
  [[nodiscard]] double tail_bound(int a, int i, int b, int j) const {
    const int n = size(b);
    if (j == n) return cumulative_[a][i];
    return cumulative_[a][i] + line(poses_[a][i].position, points_[orders_[b][j]]) +
           legs_[b][n] - legs_[b][j + 1];
  }

  // cost_bound of plan a with step i's task replaced by `task`, in O(1) (visit points).
  [[nodiscard]] double replaced_bound(int a, int i, int task) const {
    const int n = size(a);
    double bound = cumulative_[a][i] + line(poses_[a][i].position, points_[task]);
    if (i + 1 < n) bound += leg_bound(task, orders_[a][i + 1]) + legs_[a][n] - legs_[a][i + 2];
    return bound;
  }
  // Whether swapping step i of plan a with step j of plan b != a is hopeless, in O(1).
  [[nodiscard]] bool hopeless_swap(int a, int i, int b, int j) const {
    return !points_.empty() && hopeless(a, replaced_bound(a, i, orders_[b][j]), b,
                                        replaced_bound(b, j, orders_[a][i]));
  }
  // Whether reversing steps i..j of plan a is hopeless, in O(1) (the legs inside the run
  // are the same straight lines backwards).
  [[nodiscard]] bool hopeless_reversal(int a, int i, int j) const {
    if (points_.empty()) return false;
    const std::vector<int>& order = orders_[a];
    const int n = size(a);
    double bound = cumulative_[a][i] + line(poses_[a][i].position, points_[order[j]]) +
                   legs_[a][j + 1] - legs_[a][i + 1];
    if (j + 1 < n) bound += leg_bound(order[i], order[j + 1]) + legs_[a][n] - legs_[a][j + 2];
    return hopeless(a, bound, -1, 0);
  }

  // positions_ = the (plan, position) pairs of the plans other than a where
  // near_position(plan, position, segment's front, back) holds, sorted.
  void near_positions(int a) {
    positions_.clear();
    for (const int u : near_list_[segment_.front()]) {  // u, then the segment
      const auto [b, k] = where_[u];
      if (b >= 0 && b != a && k + 1 >= pinned_[b]) positions_.emplace_back(b, k + 1);
    }
    for (const int u : near_list_[segment_.back()]) {  // the segment, then u
      const auto [b, k] = where_[u];
      if (b >= 0 && b != a && k >= pinned_[b]) positions_.emplace_back(b, k);
    }
    for (int b = 0; b < agents_; ++b) {
      if (b != a && orders_[b].empty()) positions_.emplace_back(b, 0);
    }
    std::sort(positions_.begin(), positions_.end());
    positions_.erase(std::unique(positions_.begin(), positions_.end()), positions_.end());
  }

  // The segment (segment_, taken from plan a at i, leaving rest_) before position j of
  // plan b != a.
  bool insert_segment(int a, int i, int b, int j) {
    candidate_a_ = rest_;
    spliced(candidate_b_, orders_[b], j);
    return offer(a, candidate_a_, i, b, candidate_b_, j);
  }

  // The same test against `base` (a plan with the segment taken out).
  [[nodiscard]] bool near_empty_position(const std::vector<int>& base, int j) const {
    if (near_.empty() || base.empty()) return true;
    const int n = static_cast<int>(base.size());
    return (j > 0 && near(base[j - 1], segment_.front())) ||
           (j < n && near(base[j], segment_.back()));
  }

  // out = base with segment_ inserted before position j.
  void spliced(std::vector<int>& out, const std::vector<int>& base, int j) const {
    out.assign(base.begin(), base.begin() + j);
    out.insert(out.end(), segment_.begin(), segment_.end());
    out.insert(out.end(), base.begin() + j, base.end());
  }

  bool swaps() {
    bool any = false;
    for (int a = 0; a < agents_; ++a) {
      for (int i = pinned_[a]; i < size(a) && !out_of_time(); ++i) {
        if (!near_list_.empty()) {
          any = listed_swaps(a, i) || any;
          continue;
        }
        for (int b = a; b < agents_; ++b) {
          for (int j = b == a ? i + 1 : pinned_[b]; j < size(b) && i < size(a); ++j) {
            if (!near(orders_[a][i], orders_[b][j])) continue;
            if (b == a) {
              candidate_a_ = orders_[a];
              std::swap(candidate_a_[i], candidate_a_[j]);
              if (offer(a, candidate_a_, i, -1, candidate_b_, 0)) any = true;
              continue;
            }
            if (hopeless_swap(a, i, b, j)) continue;
            candidate_a_ = orders_[a];
            candidate_b_ = orders_[b];
            std::swap(candidate_a_[i], candidate_b_[j]);
            if (offer(a, candidate_a_, i, b, candidate_b_, j)) any = true;
          }
        }
      }
    }
    return any;
  }

  // The swaps of step i of plan a with the near steps after it (later in plan a, or in a
  // later plan): the candidates of the full scan above in its order (plan, then position),
  // gathered from the step's near tasks; gathered again after a swap, which changes the
  // step, from the position after the swap.
  bool listed_swaps(int a, int i) {
    bool any = false;
    std::pair<int, int> from{a, i + 1};
    bool gather = true;
    while (gather) {
      gather = false;
      positions_.clear();
      for (const int u : near_list_[orders_[a][i]]) {
        const std::pair<int, int> at = where_[u];
        if (at >= from && at.first >= 0 && at.second >= pinned_[at.first]) {
          positions_.push_back(at);
        }
      }
      std::sort(positions_.begin(), positions_.end());
      for (const auto& [b, j] : positions_) {
        if (b != a && hopeless_swap(a, i, b, j)) continue;
        candidate_a_ = orders_[a];
        if (b == a) {
          std::swap(candidate_a_[i], candidate_a_[j]);
          if (!offer(a, candidate_a_, i, -1, candidate_b_, 0)) continue;
        } else {
          candidate_b_ = orders_[b];
          std::swap(candidate_a_[i], candidate_b_[j]);
          if (!offer(a, candidate_a_, i, b, candidate_b_, j)) continue;
        }
        any = true;
        from = {b, j + 1};
        gather = true;
        break;
      }
    }
    return any;
  }

  bool two_opt() {
    bool any = false;
    for (int a = 0; a < agents_; ++a) {
      for (int i = pinned_[a]; i < size(a) && !out_of_time(); ++i) {
        for (int j = i + 2; j < size(a); ++j) {  // runs of 2 are swaps
          if (hopeless_reversal(a, i, j)) continue;
          candidate_a_ = orders_[a];
          std::reverse(candidate_a_.begin() + i, candidate_a_.begin() + j + 1);
          if (offer(a, candidate_a_, i, -1, candidate_b_, 0)) any = true;
        }
      }
    }
    return any;
  }

  bool tail_exchanges() {
    bool any = false;
    for (int a = 0; a < agents_; ++a) {
      for (int b = a + 1; b < agents_ && !out_of_time(); ++b) {
        for (int i = pinned_[a]; i <= size(a); ++i) {
          for (int j = pinned_[b]; j <= size(b) && i <= size(a); ++j) {
            if (i == size(a) && j == size(b)) continue;
            if (exchange_tails(a, i, b, j)) any = true;
          }
        }
      }
    }
    return any;
  }

  const Problem& problem_;
  const CostModel& model_;
  const LocalSearchOptions& options_;
  LocalSearchStats& stats_;
  int agents_;
  const Deadline& deadline_;
  mutable std::int64_t next_clock_check_ = 0;
  int tasks_ = 0;
  std::vector<sim::Vec2> points_;  // [task]: its point (when every task is a visit point)
  std::vector<TravelTaskEnds> ends_;  // [task]: when some are not, and nothing is pinned
  static constexpr double kInfinityMetres = std::numeric_limits<double>::infinity();
  std::vector<std::uint8_t> near_;  // [i * tasks + j]: j among i's nearest (candidate lists)
  std::vector<std::vector<int>> near_list_;  // [i]: the j with near(i, j), ascending
  std::vector<std::pair<int, int>> where_;   // [task]: (plan, position); plan -1: none
  std::vector<std::pair<int, int>> positions_;  // reused buffer of (plan, position)
  std::vector<std::vector<double>> legs_;  // [a][k]: straight legs among a's first k steps
  std::vector<int> pinned_;
  mutable bool dirty_ = true;
  mutable Objective cached_;
  mutable std::array<std::pair<int, double>, 3> longest_{};  // (agent, time), longest first
  std::vector<int> segment_, rest_, candidate_a_, candidate_b_;  // reused buffers
  TaskOrders orders_;
  std::vector<PlanValue> values_;
  std::vector<std::vector<sim::Pose>> poses_;      // [a][k]: pose after k steps
  std::vector<std::vector<double>> cumulative_;    // [a][k]: metres after k steps
};

}  // namespace

namespace {

Allocation improve_until(const Problem& problem, const CostModel& model,
                         const Allocation& start, const std::vector<int>& pinned,
                         const LocalSearchOptions& options,
                         const Deadline& deadline, LocalSearchStats* stats) {
  LocalSearchStats local;
  LocalSearchStats& s = stats ? *stats : local;
  Allocation baseline = cost_orders(problem, model, task_orders(start));
  if (problem.agents.empty()) return baseline;
  Search search(problem, model, pinned, options, deadline, s);
  search.reset(task_orders(start));
  search.descend();
  TaskOrders best = search.orders();
  Objective best_objective = search.current();
  std::mt19937 rng(options.seed);  // fixed: the search is deterministic
  for (int k = 0; k < options.kicks && !search.exhausted(); ++k) {
    search.reset(best);
    if (!search.kick(rng, 1 + k % 3)) break;
    search.descend();
    if (better(search.current(), best_objective)) {
      best = search.orders();
      best_objective = search.current();
      ++s.kicks_improved;
    }
  }
  Allocation result = cost_orders(problem, model, best);
  return better(objective(result), objective(baseline)) ? result : baseline;
}

}  // namespace

Allocation improve_allocation(const Problem& problem, const CostModel& model,
                              const Allocation& start, const std::vector<int>& pinned,
                              const LocalSearchOptions& options, LocalSearchStats* stats) {
  return improve_until(problem, model, start, pinned, options, Deadline(options), stats);
}

namespace {

Allocation improved_allocate_with(const Problem& problem, const CostModel& model,
                                  const TaskOrders& prefixes, const LocalSearchOptions& options,
                                  const Deadline& deadline, LocalSearchStats* stats) {
  using Construction = LocalSearchOptions::Construction;
  const bool nothing_pinned = std::all_of(prefixes.begin(), prefixes.end(),
                                          [](const std::vector<int>& p) { return p.empty(); });
  const bool partition =
      nothing_pinned && (options.construction == Construction::Partition ||
                         (options.construction == Construction::Better &&
                          static_cast<int>(problem.tasks.size()) > options.partition_above));
  if (partition) {
    LocalSearchStats local;
    LocalSearchStats& s = stats ? *stats : local;
    if (const std::optional<TaskOrders> orders =
            partition_construct(problem, model, {}, &s.evaluations)) {
      Allocation start = cost_orders(problem, model, *orders);
      if (options.construction == Construction::Better) {
        Allocation greedy = greedy_allocate(problem, model);
        if (!better(objective(start), objective(greedy))) start = std::move(greedy);
      }
      return improve_until(problem, model, start, {}, options, deadline, &s);
    }
  }
  const Allocation greedy = greedy_allocate(problem, model, prefixes);
  // The pinned steps are the prefix tasks the greedy kept (valid, not duplicated).
  std::vector<int> pinned(problem.agents.size(), 0);
  for (std::size_t a = 0; a < pinned.size() && a < prefixes.size(); ++a) {
    const std::vector<PlanStep>& steps = greedy.plans[a].steps;
    int k = 0;  // prefix entries the greedy dropped (invalid, taken) are skipped
    for (int t : prefixes[a]) {
      if (k < static_cast<int>(steps.size()) && steps[k].task == t) ++k;
    }
    pinned[a] = k;
  }
  return improve_until(problem, model, greedy, pinned, options, deadline, stats);
}

}  // namespace

Allocation improved_allocate(const Problem& problem, const CostModel& model,
                             const TaskOrders& prefixes, const LocalSearchOptions& options,
                             LocalSearchStats* stats) {
  const Deadline deadline(options);  // the preparation counts in the time budget
  // Lines and sweeps priced with their executions computed once (the same prices).
  const PreparedTravelModel prepared(problem, model);
  return improved_allocate_with(problem, prepared.active() ? prepared : model, prefixes,
                                options, deadline, stats);
}

Allocation best_allocate(const Problem& problem, const CostModel& model,
                         const TaskOrders& prefixes, const ExactFitOptions& exact,
                         const LocalSearchOptions& options) {
  Allocation best = improved_allocate(problem, model, prefixes, options);
  std::size_t pinned = 0;
  for (const std::vector<int>& p : prefixes) pinned += p.size();
  const std::size_t open = problem.tasks.size() - std::min(pinned, problem.tasks.size());
  if (open == 0 || open > static_cast<std::size_t>(std::max(0, exact.max_tasks))) return best;
  // The prefixes the greedy kept (it drops invalid or repeated entries): the pinned steps.
  TaskOrders kept(problem.agents.size());
  for (std::size_t a = 0; a < kept.size() && a < prefixes.size(); ++a) {
    const std::vector<PlanStep>& steps = best.plans[a].steps;
    for (int t : prefixes[a]) {
      if (kept[a].size() < steps.size() && steps[kept[a].size()].task == t) kept[a].push_back(t);
    }
  }
  const FleetOptimum optimum = fleet_optimum(problem, model, objective(best).makespan,
                                             exact.max_evaluations, kept);
  if (!optimum.orders) return best;
  Allocation exact_allocation = cost_orders(problem, model, *optimum.orders);
  return better(objective(exact_allocation), objective(best)) ? exact_allocation : best;
}

Allocation allocate(AllocatorKind kind, const Problem& problem, const CostModel& model,
                    const TaskOrders& prefixes) {
  switch (kind) {
    case AllocatorKind::Greedy:
      return greedy_allocate(problem, model, prefixes);
    case AllocatorKind::Improved:
      return best_allocate(problem, model, prefixes);
  }
  return greedy_allocate(problem, model, prefixes);
}

}  // namespace csl::ccs
