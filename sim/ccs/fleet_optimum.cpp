#include "sim/ccs/fleet_optimum.h"

#include <algorithm>
#include <vector>

#include "sim/ccs/exact.h"

namespace csl::ccs {
namespace {

class BranchAndBound {
 public:
  BranchAndBound(const Problem& problem, const CostModel& model, double best,
                 std::int64_t max_evaluations, const Allocation& prefix,
                 std::vector<int> free_tasks)
      : p_(problem), model_(model), prefix_(prefix), free_(std::move(free_tasks)), best_(best),
        max_(max_evaluations), n_(static_cast<int>(free_.size())),
        a_(static_cast<int>(problem.agents.size())), current_(problem.agents.size()) {}

  FleetOptimum run() {
    if (a_ > 0) plan(0, (1u << n_) - 1, start_pose(0), start_time(0));
    FleetOptimum r{best_, evaluations_ <= max_, evaluations_, std::nullopt};
    if (found_) r.orders = best_orders_;
    return r;
  }

 private:
  [[nodiscard]] sim::Pose start_pose(int a) const {
    const AgentPlan& plan = prefix_.plans[a];
    return plan.steps.empty() ? p_.agents[a].pose : plan.steps.back().end;
  }
  [[nodiscard]] double start_time(int a) const { return prefix_.plans[a].completion_time(); }
  [[nodiscard]] bool closed(int a) const { return prefix_.plans[a].closed; }

  // Agent `a` is at `at` after `time` seconds; `left` are the free tasks no plan holds.
  void plan(int a, unsigned left, const sim::Pose& at, double time) {
    if (evaluations_ > max_) return;
    if (left == 0) {
      const double makespan = time_so_far(time, a);
      if (makespan < cut()) {
        best_ = makespan;
        best_orders_ = current_;
        found_ = true;
      }
      return;
    }
    if (!reachable(a, at, time, left)) return;
    const Agent& agent = p_.agents[a];
    if (!closed(a)) {
      for (int t = 0; t < n_; ++t) {
        if (!(left & (1u << t))) continue;
        const StepCost c = model_.append(agent, at, p_.tasks[free_[t]].geometry);
        ++evaluations_;
        const double next = time + c.cost / agent.speed;
        if (next >= cut()) continue;
        current_[a].push_back(free_[t]);
        plan(a, left & ~(1u << t), c.end, next);
        current_[a].pop_back();
      }
    }
    // Close this plan; the next agents take the rest.
    if (a + 1 < a_) {
      closed_.push_back(time);
      plan(a + 1, left, start_pose(a + 1), start_time(a + 1));
      closed_.pop_back();
    }
  }

  [[nodiscard]] double cut() const { return best_ * (1 - 1e-12); }
  // The makespan so far: the plans closed, this one, and the prefixes still to come.
  [[nodiscard]] double time_so_far(double time, int a) const {
    double m = time;
    for (double c : closed_) m = std::max(m, c);
    for (int b = a + 1; b < a_; ++b) m = std::max(m, start_time(b));
    return m;
  }

  // Every task left is within reach (straight line, before the best makespan) of agent
  // a from where it is now, or of an agent still to plan from where it starts.
  [[nodiscard]] bool reachable(int a, const sim::Pose& at, double time, unsigned left) const {
    for (int t = 0; t < n_; ++t) {
      const sim::TaskGeometry& g = p_.tasks[free_[t]].geometry;
      if (!(left & (1u << t)) || g.points.empty()) continue;
      const sim::Vec2& point = g.points.front();
      bool some = !closed(a) &&
                  time + (point - at.position).norm() * (1 - 1e-9) / p_.agents[a].speed < cut();
      for (int b = a + 1; b < a_ && !some; ++b) {
        const double d = (point - start_pose(b).position).norm();
        some = !closed(b) && start_time(b) + d * (1 - 1e-9) / p_.agents[b].speed < cut();
      }
      if (!some) return false;
    }
    return true;
  }

  const Problem& p_;
  const CostModel& model_;
  const Allocation& prefix_;
  std::vector<int> free_;  // task indices outside every prefix
  double best_;
  std::int64_t max_;
  std::int64_t evaluations_ = 0;
  int n_, a_;
  std::vector<double> closed_;  // completion times of the plans already closed
  TaskOrders current_, best_orders_;
  bool found_ = false;
};

}  // namespace

FleetOptimum fleet_optimum(const Problem& problem, const CostModel& model, double upper_bound,
                           std::int64_t max_evaluations, const TaskOrders& prefixes) {
  TaskOrders pinned = prefixes;
  pinned.resize(problem.agents.size());
  std::vector<bool> in_prefix(problem.tasks.size(), false);
  for (const std::vector<int>& order : pinned) {
    for (int t : order) {
      if (t < 0 || t >= static_cast<int>(problem.tasks.size()) || in_prefix[t]) return {};
      in_prefix[t] = true;
    }
  }
  std::vector<int> free_tasks;
  for (std::size_t t = 0; t < problem.tasks.size(); ++t) {
    if (in_prefix[t]) continue;
    if (never_ends(problem.tasks[t].geometry.kind)) return {};
    free_tasks.push_back(static_cast<int>(t));
  }
  if (free_tasks.size() > static_cast<std::size_t>(kExactMaxTasks)) return {};
  const Allocation prefix = cost_orders(problem, model, pinned);
  if (free_tasks.empty()) return FleetOptimum{objective(prefix).makespan, true, 0, std::nullopt};
  BranchAndBound search(problem, model, upper_bound * (1 + 1e-9), max_evaluations, prefix,
                        free_tasks);
  FleetOptimum r = search.run();
  if (r.orders) {
    for (std::size_t a = 0; a < pinned.size(); ++a) {
      r.orders->at(a).insert(r.orders->at(a).begin(), pinned[a].begin(), pinned[a].end());
    }
  }
  r.makespan = std::min(r.makespan, upper_bound);
  return r;
}

}  // namespace csl::ccs
