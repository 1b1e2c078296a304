#include "experiment/fleet_optimum.h"

#include <algorithm>
#include <vector>

#include "sim/ccs/exact.h"

namespace csl::experiment {
namespace {

class BranchAndBound {
 public:
  BranchAndBound(const ccs::Problem& problem, const ccs::CostModel& model, double best,
                 std::int64_t max_evaluations)
      : p_(problem), model_(model), best_(best), max_(max_evaluations),
        n_(static_cast<int>(problem.tasks.size())), a_(static_cast<int>(problem.agents.size())) {}

  FleetOptimum run() {
    if (a_ > 0) plan(0, (1u << n_) - 1, p_.agents[0].pose, 0);
    return FleetOptimum{best_, evaluations_ <= max_, evaluations_};
  }

 private:
  // Agent `a` is at `at` after `time` seconds; `left` are the tasks no plan holds.
  void plan(int a, unsigned left, const sim::Pose& at, double time) {
    if (evaluations_ > max_) return;
    if (left == 0) {
      best_ = std::min(best_, time_so_far(time));
      return;
    }
    if (!reachable(a, at, time, left)) return;
    const ccs::Agent& agent = p_.agents[a];
    for (int t = 0; t < n_; ++t) {
      if (!(left & (1u << t))) continue;
      const ccs::StepCost c = model_.append(agent, at, p_.tasks[t].geometry);
      ++evaluations_;
      const double next = time + c.cost / agent.speed;
      if (next >= cut()) continue;
      plan(a, left & ~(1u << t), c.end, next);
    }
    // Close this plan; the next agents take the rest.
    if (a + 1 < a_) {
      closed_.push_back(time);
      plan(a + 1, left, p_.agents[a + 1].pose, 0);
      closed_.pop_back();
    }
  }

  [[nodiscard]] double cut() const { return best_ * (1 - 1e-12); }
  [[nodiscard]] double time_so_far(double time) const {
    double m = time;
    for (double c : closed_) m = std::max(m, c);
    return m;
  }

  // Every task left is within reach (straight line, before the best makespan) of agent
  // a from where it is now, or of an agent still to plan from where it starts.
  [[nodiscard]] bool reachable(int a, const sim::Pose& at, double time, unsigned left) const {
    for (int t = 0; t < n_; ++t) {
      if (!(left & (1u << t)) || p_.tasks[t].geometry.points.empty()) continue;
      const sim::Vec2& point = p_.tasks[t].geometry.points.front();
      bool some = time + (point - at.position).norm() * (1 - 1e-9) / p_.agents[a].speed < cut();
      for (int b = a + 1; b < a_ && !some; ++b) {
        const double d = (point - p_.agents[b].pose.position).norm();
        some = d * (1 - 1e-9) / p_.agents[b].speed < cut();
      }
      if (!some) return false;
    }
    return true;
  }

  const ccs::Problem& p_;
  const ccs::CostModel& model_;
  double best_;
  std::int64_t max_;
  std::int64_t evaluations_ = 0;
  int n_, a_;
  std::vector<double> closed_;     // completion times of the plans already closed
};

}  // namespace

FleetOptimum fleet_optimum(const ccs::Problem& problem, const ccs::CostModel& model,
                           double upper_bound, std::int64_t max_evaluations) {
  if (problem.tasks.size() > static_cast<std::size_t>(ccs::kExactMaxTasks)) return {};
  for (const ccs::Task& t : problem.tasks) {
    if (ccs::never_ends(t.geometry.kind)) return {};
  }
  if (problem.tasks.empty()) return FleetOptimum{0, true, 0};
  BranchAndBound search(problem, model, upper_bound * (1 + 1e-9), max_evaluations);
  FleetOptimum r = search.run();
  r.makespan = std::min(r.makespan, upper_bound);
  return r;
}

}  // namespace csl::experiment
