#pragma once
// The local search's state (local_search.h; docs/CCS.md, "The improved allocator at
// scale"): the current task orders, their values, and per plan the poses and cumulative
// costs after each step, so that a candidate is costed from its first changed step; the
// bounds that reject candidates before they are costed; and the neighbourhoods that move
// between allocations. Internal to local_search*.cpp. Its parts, one file each:
//   local_search_state.cpp      the state, the costs, the bounds and offer (take a
//                               candidate if strictly better);
//   local_search_moves.cpp      the descent and its neighbourhoods;
//   local_search_kicks.cpp      the perturbations between descents;
//   local_search.cpp            the driver: descents and kicks within the budgets, the
//                               allocators.
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "sim/ccs/cost_model.h"
#include "sim/ccs/local_search.h"
#include "sim/ccs/local_search_deadline.h"
#include "sim/ccs/lower_bound.h"
#include "sim/ccs/plan.h"
#include "sim/ccs/problem.h"

namespace csl::ccs::local_search_internal {

struct PlanValue {
  double time = 0;  // seconds
  double cost = 0;  // metres
  bool valid = true;
};

class LocalSearch {
 public:
  LocalSearch(const Problem& problem, const CostModel& model, const std::vector<int>& pinned,
              const LocalSearchOptions& options, const Deadline& deadline,
              LocalSearchStats& stats);

  // Starts from `orders` (the pinned steps kept first).
  void reset(const TaskOrders& orders);

  [[nodiscard]] const TaskOrders& orders() const { return orders_; }
  [[nodiscard]] Objective current() const {
    refresh();
    return cached_;
  }
  // What the search ranks by: the makespan, then the tie-break (LocalSearchOptions::
  // tie_break): the total cost, or with the longest plans' tie-break the sum of
  // longest_plans_term over the plans (in total_cost's place), so that plan.h's better
  // compares two rankings.
  [[nodiscard]] Objective ranked() const {
    refresh();
    return longest_plans_ ? Objective{cached_.makespan, tie_sum_} : cached_;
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
  void descend();

  // A perturbation: `moves` random runs of 1..2 steps, each taken from a plan (the longest
  // one first) to a random position of another plan. The generator has a fixed seed, so
  // the search stays deterministic. False if there is nothing to move.
  bool kick(std::mt19937& rng, int moves);

  // The other kick (LocalSearchOptions::Kick::RuinRecreate; local_search_ruin.cpp): strings
  // of tasks near a random task (every other kick one of the longest plan's) removed from
  // a few plans (pinned steps and a last track task stay), then put back one by one at the
  // position that costs least, the makespan included. False if there is nothing to move.
  bool ruin_and_recreate(std::mt19937& rng);
  // The current plans are a local optimum: the next descent starts with no plan changed.
  void settled() {
    changed_.assign(agents_, 0);
    scan_.assign(agents_, 0);
  }

 private:
  [[nodiscard]] int size(int a) const { return static_cast<int>(orders_[a].size()); }
  // The steps of plan a that may move: after its pinned ones, before a track task that
  // ends it.
  [[nodiscard]] int movable(int a) const { return movable_end(a) - pinned_[a]; }

  // The objective and the three longest plans, recomputed (O(A)) only after a plan
  // changed, so that a candidate is judged in O(1) plus its own plans, whatever the fleet.
  void refresh() const {
    if (!dirty_) return;
    cached_ = objective_of(values_, -1, {}, -1, {});
    tie_sum_ = 0;
    if (longest_plans_) {
      for (const PlanValue& v : values_) tie_sum_ += longest_plans_term(v.time);
    }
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
  // decisions as the exact costs (a candidate it rejects, they reject). Built for one pair
  // of plans, with what does not depend on the bounds read once (the scans test many
  // candidates of one pair); valid until a plan changes.
  class HopelessTest {
   public:
    [[nodiscard]] bool operator()(double lb_a, double lb_b) const {
      const double time_a = lb_a / speed_a_;
      const double time_b = has_b_ ? lb_b / speed_b_ : 0.0;
      if (std::max({others_, time_a, time_b}) > limit_) return true;
      // The makespan cannot drop if a plan the move leaves alone already reaches it; then
      // the tie-break decides, and plan times are at least their metres over the speed.
      if (!tie_decides_) return false;
      if (longest_plans_) {
        const double least =
            plans_term(time_a, tie_scale_) + (has_b_ ? plans_term(time_b, tie_scale_) : 0.0);
        return tie_rest_ + least >= tie_floor_;
      }
      return rest_ + lb_a + lb_b >= total_floor_;
    }

   private:
    friend class LocalSearch;
    double speed_a_ = 1, speed_b_ = 1, others_ = 0, limit_ = 0;
    bool has_b_ = false, tie_decides_ = false, longest_plans_ = false;
    double tie_scale_ = 1, tie_rest_ = 0, tie_floor_ = 0;  // the longest plans' tie-break
    double rest_ = 0, total_floor_ = 0;                    // the total cost's
  };
  [[nodiscard]] HopelessTest hopeless_test(int a, int b) const;
  [[nodiscard]] bool hopeless(int a, double lb_a, int b, double lb_b) const {
    return hopeless_test(a, b)(lb_a, lb_b);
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
  // from b's straight-leg sums (visit points only; b may be a).
  [[nodiscard]] double tail_bound(int a, int i, int b, int j) const {
    const int n = size(b);
    if (j == n) return cumulative_[a][i];
    return cumulative_[a][i] + line(poses_[a][i].position, points_[orders_[b][j]]) +
           legs_[b][n] - legs_[b][j + 1];
  }

  // cost_bound of plan a with segment_ (taken out at i, its inner legs: segment_legs)
  // put back before position j of rest_, in O(1) from rest_legs_ (visit points only):
  // what offer bounds the move within plan a by, from step min(i, j).
  [[nodiscard]] double within_bound(int a, int i, int j, double segment_legs) const {
    const int n = static_cast<int>(rest_.size());
    const auto rest_legs = [&](int from, int to) {  // straight legs rest_[from] .. rest_[to]
      return rest_legs_[to + 1] - rest_legs_[from + 1];
    };
    const int first = std::min(i, j);
    double bound = cumulative_[a][first];
    if (j <= i) {
      bound += line(poses_[a][j].position, points_[segment_.front()]);
    } else {
      bound += line(poses_[a][i].position, points_[rest_[i]]) + rest_legs(i, j - 1) +
               leg_bound(rest_[j - 1], segment_.front());
    }
    bound += segment_legs;
    if (j < n) bound += leg_bound(segment_.back(), rest_[j]) + rest_legs(j, n - 1);
    return bound;
  }

  // Whether every exchange of tails between plans a and b is hopeless, in O(1) (visit
  // points only): the two new plans together cost at least both plans' least split and
  // one new leg, at least the distance between their boxes (PlanReach); the same test
  // as hopeless with that sum shared the way that favours the candidate most, so a pair
  // it rejects, hopeless rejects candidate by candidate.
  [[nodiscard]] bool hopeless_pair(int a, int b) const;

  // Lower bounds of every exchange of plan a's tail from step i with a tail of plan b, in
  // O(1) (visit points only), {a's new plan, b's new plan}: a keeps at least its first i
  // steps, and b its kept steps and a's tail with a leg into it no shorter than the
  // distance from b's box (PlanReach). A hopeless_test is monotone in both bounds, so a
  // cut these make hopeless is hopeless with every tail of b.
  [[nodiscard]] std::pair<double, double> cut_bounds(int a, int i, int b) const;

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

  // Plan a's poses, costs, value, positions and straight legs, recomputed after it changed.
  void rebuild(int a);

  // Whether the moves of plan a are worth scanning: it changed since the pass before, or in
  // this one, or it is the longest (a move between two plans that did not change, neither
  // holding the makespan, was rejected before and would be again).
  [[nodiscard]] bool active(int a) const {
    if (!options_.only_changed_plans || scan_[a] || changed_[a]) return true;
    refresh();
    return a == longest_[0].first;
  }

  // Whether `order` puts a step after its kept steps' last (before `first`) and that one
  // is a track task, which never ends (a move onto the end of a plan that ends with one).
  [[nodiscard]] bool ends_after_kept_step(const std::vector<int>& order, int first) const {
    return first > 0 && first < static_cast<int>(order.size()) &&
           never_ends(problem_.tasks[order[first - 1]].geometry.kind);
  }

  // The value of `order` for agent a, reusing the current plan's first `first` steps.
  PlanValue cost_from(int a, const std::vector<int>& order, int first, bool record = false);

  // cost_from(plan, order, first) for plan a (lb_a: the bound of a's new order) or plan b
  // (lb_b) of offer's candidate, given up (invalid) at the first step after which what it
  // has cost plus the straight legs of the rest make the candidate hopeless: the same
  // decisions as costing it in full (hopeless holds for any lower bound), fewer evaluations.
  PlanValue cost_while_hopeful(int plan, const std::vector<int>& order, int first, int a,
                               double lb_a, int b, double lb_b);

  // The one loop of both: costs `order` for `plan` from step `first`, recording the poses
  // and costs when `record`, given up (invalid) after step k when stop(k, cost so far).
  template <class Stop>
  PlanValue cost_steps(int plan, const std::vector<int>& order, int first, bool record,
                       Stop&& stop);

  [[nodiscard]] Objective objective_of(const std::vector<PlanValue>& values, int a,
                                       const PlanValue& va, int b, const PlanValue& vb) const;
  // A plan's share of the longest plans' tie-break: (time / the start's makespan)^8.
  [[nodiscard]] double longest_plans_term(double time) const {
    return plans_term(time, tie_scale_);
  }
  [[nodiscard]] static double plans_term(double time, double scale) {
    const double x = time * scale;
    const double x2 = x * x, x4 = x2 * x2;
    return x4 * x4;
  }
  // The shares of plans a and (if b >= 0) b at these times, and at their current times.
  [[nodiscard]] double pair_term(int b, double time_a, double time_b) const {
    return longest_plans_term(time_a) + (b >= 0 ? longest_plans_term(time_b) : 0.0);
  }
  [[nodiscard]] double pair_term_now(int a, int b) const {
    return pair_term(b, values_[a].time, b >= 0 ? values_[b].time : 0.0);
  }

  // A lower bound of order's cost for agent a, exact over the first `first` steps: the
  // model's bound for the next step, then straight lines between consecutive visit points
  // (every model prices a path, never shorter than the straight line). When every task is
  // a visit point, the next step's bound is the straight line too, from the points kept
  // side by side (no virtual call, no task record to fetch: with a thousand tasks those
  // cache misses were a sixth of the search's time).
  double cost_bound(int a, const std::vector<int>& order, int first) const;

  // Takes the candidate (new orders for a and, if b >= 0, b) if strictly better. Bounds
  // first: most candidates are rejected without costing a single step.
  bool offer(int a, std::vector<int>& order_a, int first_a, int b, std::vector<int>& order_b,
             int first_b);

  // Moves that can shorten the longest plan, tried first on large instances: with many
  // vehicles only a move that touches the longest plan lowers the makespan, and a full
  // pass (tail exchanges alone are O(A^2 L^2) candidates) costs far more than these.
  // Repeated while one helps (the longest plan may then be another).
  bool longest_plan_moves();

  // The first improving move of plan a's: a segment of it moved (next to a near task, as
  // in segment_moves), a run of it reversed, a step of it swapped with a near step of
  // another plan, its tail exchanged with another plan's.
  bool improve_plan(int a);

  // Plan a after step i takes plan b's tail after step j, and b takes a's.
  bool exchange_tails(int a, int i, int b, int j);
  // The exchanges of plans a's and b's tails, from (i, j) on in the full scan's order (by
  // i, then j), each bounded in O(1) first: takes the first that improves and returns
  // true with (i, j) at it.
  bool exchange_tails_from(int a, int b, int& i, int& j);

  // Each neighbourhood scans all its moves once, taking every improving one as it goes
  // (the loop bounds are re-read, so a move that changes a plan's length is safe); it
  // returns whether it took any. Candidates are built in reused buffers.
  bool segment_moves();

  bool move_segment(int a, int i, int length, bool reversed);

  // positions_ = the (plan, position) pairs of the plans other than a where
  // near_position(plan, position, segment's front, back) holds, sorted; only of the plans
  // whose moves with a are scanned (active(a) or active(plan)).
  void near_positions(int a);

  // With candidate lists: whether some step of plan a after its pinned ones has a near
  // task in another active plan, or another active plan is empty. When a is inactive and
  // this fails, no segment move or swap of a is scanned (each would pair a with an
  // inactive plan), so both skip a whole.
  [[nodiscard]] bool near_an_active_plan(int a) const;

  // The segment (segment_, taken from plan a at i, leaving rest_) before position j of
  // plan b != a.
  bool insert_segment(int a, int i, int b, int j);

  bool swaps();

  // The swaps of step i of plan a with the near steps after it (later in plan a, or in a
  // later plan): the candidates of the full scan above in its order (plan, then position),
  // gathered from the step's near tasks; gathered again after a swap, which changes the
  // step, from the position after the swap.
  bool listed_swaps(int a, int i);

  bool two_opt();

  bool tail_exchanges();

  // Ruin and recreate's neighbours (adjacent_) and the tasks' first points, computed once.
  void prepare_ruin();
  // The end of plan a's steps that may move, and of the places a step may be put: before a
  // track task that ends it (pinned or not).
  [[nodiscard]] int movable_end(int a) const;
  // Puts `task` where it costs least (straight lines for every position, the model for the
  // best few), then rebuilds that plan.
  void insert_cheapest(int task, std::mt19937& rng);

  const Problem& problem_;
  const CostModel& model_;
  const LocalSearchOptions& options_;
  LocalSearchStats& stats_;
  int agents_;
  const Deadline& deadline_;
  mutable std::int64_t next_clock_check_ = 0;
  int tasks_ = 0;
  std::vector<sim::Vec2> points_;  // [task]: its point (when every task is a visit point)
  std::vector<TravelTaskEnds> ends_;  // [task]: when some are not
  static constexpr double kInfinityMetres = std::numeric_limits<double>::infinity();
  std::vector<std::uint8_t> near_;  // [i * tasks + j]: j among i's nearest (candidate lists)
  std::vector<std::vector<int>> near_list_;  // [i]: the j with near(i, j), ascending
  std::vector<std::pair<int, int>> where_;   // [task]: (plan, position); plan -1: none
  std::vector<std::pair<int, int>> positions_;  // reused buffer of (plan, position)
  std::vector<std::uint64_t> position_keys_;    // near_positions' buffer
  std::vector<std::vector<double>> legs_;  // [a][k]: straight legs among a's first k steps
  // [a]: what bounds every tail exchange of plan a at once (visit points only): the box
  // around the positions its kept heads end at and the points its tails start with, and
  // the least over its cut points i of the head's metres plus the tail's straight legs.
  struct PlanReach {
    sim::Vec2 low{0, 0}, high{0, 0};
    double least_split = 0;
  };
  std::vector<PlanReach> reach_;
  std::vector<int> pinned_;
  bool longest_plans_ = false;  // the tie-break (LocalSearchOptions::tie_break), resolved
  double tie_scale_ = 1;        // 1 / the start's makespan
  mutable double tie_sum_ = 0;  // the sum of longest_plans_term over the plans
  mutable bool dirty_ = true;
  mutable Objective cached_;
  mutable std::array<std::pair<int, double>, 3> longest_{};  // (agent, time), longest first
  std::vector<int> segment_, rest_, candidate_a_, candidate_b_;  // reused buffers
  std::vector<double> rest_legs_;  // [k]: straight legs among rest_'s first k steps
  TaskOrders orders_;
  std::vector<PlanValue> values_;
  std::vector<std::vector<sim::Pose>> poses_;      // [a][k]: pose after k steps
  std::vector<std::vector<double>> cumulative_;    // [a][k]: metres after k steps
  std::vector<sim::Vec2> centres_;             // [task]: its first point (ruin and recreate)
  std::vector<std::vector<int>> adjacent_;     // [task]: the nearest tasks, nearest first
  std::vector<int> removed_;                   // the kick's removed tasks
  std::vector<double> rest_bound_;  // cost_while_hopeful's buffer
  std::vector<std::uint8_t> empty_;    // [a]: plan a has no steps (kept by rebuild)
  int empty_plans_ = 0;                // how many are empty: the scans for them skip at 0
  std::vector<std::uint8_t> changed_;  // [a]: changed in this pass (or since the last)
  std::vector<std::uint8_t> scan_;     // [a]: changed in the pass before
};

}  // namespace csl::ccs::local_search_internal
