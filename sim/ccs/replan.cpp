#include "sim/ccs/replan.h"

#include <algorithm>

#include "sim/ccs/greedy.h"

namespace csl::ccs {
namespace {

std::size_t planned(const Allocation& a) {
  std::size_t n = 0;
  for (const AgentPlan& p : a.plans) n += p.steps.size();
  return n;
}

}  // namespace

ReplanResult replan(const Problem& problem, const CostModel& model, const TaskOrders& current,
                    const std::vector<bool>& started, const HysteresisOptions& options,
                    AllocatorKind kind) {
  const int task_count = static_cast<int>(problem.tasks.size());
  TaskOrders kept(problem.agents.size());
  TaskOrders pinned(problem.agents.size());
  std::vector<bool> seen(problem.tasks.size(), false);
  for (std::size_t a = 0; a < problem.agents.size() && a < current.size(); ++a) {
    for (std::size_t k = 0; k < current[a].size(); ++k) {
      const int t = current[a][k];
      if (t < 0 || t >= task_count || seen[t]) continue;
      seen[t] = true;
      kept[a].push_back(t);
      if (k == 0 && a < started.size() && started[a]) pinned[a].push_back(t);
    }
  }
  ReplanResult r;
  Allocation incumbent = greedy_allocate(problem, model, kept);
  Allocation challenger = allocate(kind, problem, model, pinned);
  r.incumbent = objective(incumbent);
  r.challenger = objective(challenger);
  const double margin =
      std::max(options.relative * r.incumbent.makespan, options.absolute_seconds);
  // A challenger that plans more tasks always wins (the incumbent left some unplanned).
  r.replaced = planned(challenger) > planned(incumbent) ||
               (planned(challenger) == planned(incumbent) &&
                r.challenger.makespan < r.incumbent.makespan - margin);
  r.allocation = r.replaced ? std::move(challenger) : std::move(incumbent);
  return r;
}

}  // namespace csl::ccs
