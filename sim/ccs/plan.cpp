#include "sim/ccs/plan.h"

#include <algorithm>
#include <cmath>

namespace csl::ccs {
namespace {

bool nearly_equal(double a, double b) {
  return std::abs(a - b) <= kObjectiveEpsilon * std::max({1.0, std::abs(a), std::abs(b)});
}

}  // namespace

double AgentPlan::total_cost() const {
  double sum = 0;
  for (const PlanStep& s : steps) sum += s.cost;
  return sum;
}

Objective objective(const Allocation& allocation) {
  Objective o;
  for (const AgentPlan& p : allocation.plans) {
    o.makespan = std::max(o.makespan, p.completion_time());
    o.total_cost += p.total_cost();
  }
  return o;
}

bool better(const Objective& a, const Objective& b) {
  if (!nearly_equal(a.makespan, b.makespan)) return a.makespan < b.makespan;
  if (!nearly_equal(a.total_cost, b.total_cost)) return a.total_cost < b.total_cost;
  return false;
}

TaskOrders task_orders(const Allocation& allocation) {
  TaskOrders orders;
  orders.reserve(allocation.plans.size());
  for (const AgentPlan& p : allocation.plans) {
    std::vector<int>& order = orders.emplace_back();
    for (const PlanStep& s : p.steps) order.push_back(s.task);
  }
  return orders;
}

void append_step(AgentPlan& plan, const Agent& agent, int task_index, const Task& task,
                 const CostModel& model) {
  const sim::Pose& from = plan.steps.empty() ? agent.pose : plan.steps.back().end;
  const StepCost c = model.append(agent, from, task.geometry);
  PlanStep step;
  step.task = task_index;
  step.cost = c.cost;
  step.end = c.end;
  step.completion_time = plan.completion_time() + c.cost / agent.speed;
  plan.steps.push_back(step);
  plan.closed = never_ends(task.geometry.kind);
}

Allocation cost_orders(const Problem& problem, const CostModel& model, const TaskOrders& orders) {
  Allocation a;
  a.plans.resize(problem.agents.size());
  for (std::size_t i = 0; i < problem.agents.size() && i < orders.size(); ++i) {
    for (int t : orders[i]) {
      append_step(a.plans[i], problem.agents[i], t, problem.tasks[t], model);
    }
  }
  return a;
}

}  // namespace csl::ccs
