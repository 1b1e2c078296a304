#include "sim/ccs/local_search.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "sim/ccs/greedy.h"

namespace csl::ccs {
namespace {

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
         const LocalSearchOptions& options, LocalSearchStats& stats)
      : problem_(problem), model_(model), options_(options), stats_(stats),
        agents_(static_cast<int>(problem.agents.size())) {
    pinned_.assign(agents_, 0);
    for (int a = 0; a < agents_ && a < static_cast<int>(pinned.size()); ++a) {
      pinned_[a] = std::max(0, pinned[a]);
    }
  }

  void reset(const TaskOrders& orders) {
    orders_ = orders;
    orders_.resize(agents_);
    values_.assign(agents_, {});
    poses_.assign(agents_, {});
    cumulative_.assign(agents_, {});
    for (int a = 0; a < agents_; ++a) {
      pinned_[a] = std::min<int>(pinned_[a], static_cast<int>(orders_[a].size()));
      rebuild(a);
    }
  }

  [[nodiscard]] const TaskOrders& orders() const { return orders_; }
  [[nodiscard]] Objective current() const { return objective_of(values_, -1, {}, -1, {}); }
  [[nodiscard]] bool exhausted() const {
    return stats_.evaluations >= options_.max_evaluations;
  }

  // Repeats passes over every neighbourhood until none improves.
  void descend() {
    for (int pass = 0; pass < options_.max_passes && !exhausted(); ++pass) {
      ++stats_.passes;
      bool improved = false;
      while (!exhausted() && (segment_moves() || swaps() || two_opt() || tail_exchanges())) {
        improved = true;
      }
      if (!improved) break;
    }
  }

  // The deterministic perturbation number `k`: a segment of the longest plan goes to the
  // end of the shortest one. False if there is nothing to move.
  bool kick(int k) {
    int longest = -1, shortest = -1;
    for (int a = 0; a < agents_; ++a) {
      if (movable(a) > 0 && (longest < 0 || values_[a].time > values_[longest].time)) longest = a;
    }
    if (longest < 0) return false;
    for (int a = 0; a < agents_; ++a) {
      if (a != longest && (shortest < 0 || values_[a].time < values_[shortest].time)) shortest = a;
    }
    if (shortest < 0) return false;
    std::vector<int>& from = orders_[longest];
    const int n = movable(longest);
    const int length = std::min(n, 1 + k % 2);
    const int start = pinned_[longest] + (k / 2) % (n - length + 1);
    std::vector<int> segment(from.begin() + start, from.begin() + start + length);
    from.erase(from.begin() + start, from.begin() + start + length);
    std::vector<int>& to = orders_[shortest];
    to.insert(to.end(), segment.begin(), segment.end());
    rebuild(longest);
    rebuild(shortest);
    return true;
  }

 private:
  [[nodiscard]] int size(int a) const { return static_cast<int>(orders_[a].size()); }
  [[nodiscard]] int movable(int a) const { return size(a) - pinned_[a]; }

  void rebuild(int a) {
    const Agent& agent = problem_.agents[a];
    poses_[a].assign(1, agent.pose);
    cumulative_[a].assign(1, 0.0);
    values_[a] = cost_from(a, orders_[a], 0, true);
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

  // Takes the candidate (new orders for a and, if b >= 0, b) if strictly better.
  bool offer(int a, std::vector<int>& order_a, int first_a, int b, std::vector<int>& order_b,
             int first_b) {
    const PlanValue va = cost_from(a, order_a, first_a);
    if (!va.valid) return false;
    PlanValue vb;
    if (b >= 0) {
      vb = cost_from(b, order_b, first_b);
      if (!vb.valid) return false;
    }
    if (!better(objective_of(values_, a, va, b, vb), current())) return false;
    orders_[a].swap(order_a);
    rebuild(a);
    if (b >= 0) {
      orders_[b].swap(order_b);
      rebuild(b);
    }
    ++stats_.moves;
    return true;
  }

  bool segment_moves() {
    for (int a = 0; a < agents_; ++a) {
      for (int i = pinned_[a]; i < size(a); ++i) {
        for (int length = 1; length <= options_.max_segment && i + length <= size(a); ++length) {
          for (int reversed = 0; reversed < (length > 1 ? 2 : 1); ++reversed) {
            if (move_segment(a, i, length, reversed == 1)) return true;
          }
        }
      }
    }
    return false;
  }

  bool move_segment(int a, int i, int length, bool reversed) {
    const std::vector<int>& order = orders_[a];
    std::vector<int> segment(order.begin() + i, order.begin() + i + length);
    if (reversed) std::reverse(segment.begin(), segment.end());
    std::vector<int> rest = order;
    rest.erase(rest.begin() + i, rest.begin() + i + length);
    for (int b = 0; b < agents_; ++b) {
      if (b == a) {
        for (int j = pinned_[a]; j <= static_cast<int>(rest.size()); ++j) {
          if (j == i && !reversed) continue;
          std::vector<int> candidate = rest;
          candidate.insert(candidate.begin() + j, segment.begin(), segment.end());
          std::vector<int> none;
          if (offer(a, candidate, std::min(i, j), -1, none, 0)) return true;
        }
        continue;
      }
      for (int j = pinned_[b]; j <= size(b); ++j) {
        std::vector<int> candidate_a = rest;
        std::vector<int> candidate_b = orders_[b];
        candidate_b.insert(candidate_b.begin() + j, segment.begin(), segment.end());
        if (offer(a, candidate_a, i, b, candidate_b, j)) return true;
      }
    }
    return false;
  }

  bool swaps() {
    for (int a = 0; a < agents_; ++a) {
      for (int i = pinned_[a]; i < size(a); ++i) {
        for (int b = a; b < agents_; ++b) {
          for (int j = b == a ? i + 1 : pinned_[b]; j < size(b); ++j) {
            if (b == a) {
              std::vector<int> candidate = orders_[a];
              std::swap(candidate[i], candidate[j]);
              std::vector<int> none;
              if (offer(a, candidate, i, -1, none, 0)) return true;
              continue;
            }
            std::vector<int> candidate_a = orders_[a];
            std::vector<int> candidate_b = orders_[b];
            std::swap(candidate_a[i], candidate_b[j]);
            if (offer(a, candidate_a, i, b, candidate_b, j)) return true;
          }
        }
      }
    }
    return false;
  }

  bool two_opt() {
    for (int a = 0; a < agents_; ++a) {
      for (int i = pinned_[a]; i < size(a); ++i) {
        for (int j = i + 2; j < size(a); ++j) {  // runs of 2 are swaps
          std::vector<int> candidate = orders_[a];
          std::reverse(candidate.begin() + i, candidate.begin() + j + 1);
          std::vector<int> none;
          if (offer(a, candidate, i, -1, none, 0)) return true;
        }
      }
    }
    return false;
  }

  bool tail_exchanges() {
    for (int a = 0; a < agents_; ++a) {
      for (int b = a + 1; b < agents_; ++b) {
        for (int i = pinned_[a]; i <= size(a); ++i) {
          for (int j = pinned_[b]; j <= size(b); ++j) {
            if (i == size(a) && j == size(b)) continue;
            std::vector<int> candidate_a(orders_[a].begin(), orders_[a].begin() + i);
            candidate_a.insert(candidate_a.end(), orders_[b].begin() + j, orders_[b].end());
            std::vector<int> candidate_b(orders_[b].begin(), orders_[b].begin() + j);
            candidate_b.insert(candidate_b.end(), orders_[a].begin() + i, orders_[a].end());
            if (offer(a, candidate_a, i, b, candidate_b, j)) return true;
          }
        }
      }
    }
    return false;
  }

  const Problem& problem_;
  const CostModel& model_;
  const LocalSearchOptions& options_;
  LocalSearchStats& stats_;
  int agents_;
  std::vector<int> pinned_;
  TaskOrders orders_;
  std::vector<PlanValue> values_;
  std::vector<std::vector<sim::Pose>> poses_;      // [a][k]: pose after k steps
  std::vector<std::vector<double>> cumulative_;    // [a][k]: metres after k steps
};

}  // namespace

Allocation improve_allocation(const Problem& problem, const CostModel& model,
                              const Allocation& start, const std::vector<int>& pinned,
                              const LocalSearchOptions& options, LocalSearchStats* stats) {
  LocalSearchStats local;
  LocalSearchStats& s = stats ? *stats : local;
  Allocation baseline = cost_orders(problem, model, task_orders(start));
  if (problem.agents.empty()) return baseline;
  Search search(problem, model, pinned, options, s);
  search.reset(task_orders(start));
  search.descend();
  TaskOrders best = search.orders();
  Objective best_objective = search.current();
  for (int k = 0; k < options.kicks && !search.exhausted(); ++k) {
    search.reset(best);
    if (!search.kick(k)) break;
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

Allocation improved_allocate(const Problem& problem, const CostModel& model,
                             const TaskOrders& prefixes, const LocalSearchOptions& options,
                             LocalSearchStats* stats) {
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
  return improve_allocation(problem, model, greedy, pinned, options, stats);
}

Allocation allocate(AllocatorKind kind, const Problem& problem, const CostModel& model,
                    const TaskOrders& prefixes) {
  switch (kind) {
    case AllocatorKind::Greedy:
      return greedy_allocate(problem, model, prefixes);
    case AllocatorKind::Improved:
      return improved_allocate(problem, model, prefixes);
  }
  return greedy_allocate(problem, model, prefixes);
}

}  // namespace csl::ccs
