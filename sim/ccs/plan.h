#pragma once
// Plans and the objective.
//
// Each agent holds a plan: its ordered steps, each one task. A step's cost is the metres
// of appending it to the plan so far (CostModel::append from the previous step's end, the
// first from the agent's pose); its completion time is the plan's cumulative cost divided
// by the agent's speed, in seconds from now.
//
// The objective (docs/SEMANTICS.md section 7, the paper's "minimises the total time
// necessary to complete all missions"): the earliest completion of all tasks, i.e.
//   1. minimise the makespan = the largest completion time over all plans (seconds);
//   2. among equal makespans (within kObjectiveEpsilon relative), minimise the total
//      cost = the sum of every step's cost (metres).
#include <vector>

#include "sim/ccs/cost_model.h"
#include "sim/ccs/problem.h"

namespace csl::ccs {

struct PlanStep {
  int task = -1;               // index into Problem::tasks
  double cost = 0;             // metres of this step
  double completion_time = 0;  // seconds from now until this step is complete
  sim::Pose end;               // pose when it is complete
};

struct AgentPlan {
  std::vector<PlanStep> steps;
  [[nodiscard]] double completion_time() const {
    return steps.empty() ? 0 : steps.back().completion_time;
  }
  [[nodiscard]] double total_cost() const;
  // Closed: the last step is a track task, after which the agent takes nothing.
  bool closed = false;
};

// plans[i] is the plan of Problem::agents[i]. Tasks in no plan are unallocated.
struct Allocation {
  std::vector<AgentPlan> plans;
};

struct Objective {
  double makespan = 0;    // seconds
  double total_cost = 0;  // metres
};

inline constexpr double kObjectiveEpsilon = 1e-9;

[[nodiscard]] Objective objective(const Allocation& allocation);
// a strictly better than b: lexicographic (makespan, total cost), with relative epsilon.
[[nodiscard]] bool better(const Objective& a, const Objective& b);

// The task order of every plan (task indices), e.g. to keep an allocation and re-cost it.
using TaskOrders = std::vector<std::vector<int>>;
[[nodiscard]] TaskOrders task_orders(const Allocation& allocation);

// Appends task `task_index` (whose record is `task`) to `plan` of `agent`, costed by `model`.
void append_step(AgentPlan& plan, const Agent& agent, int task_index, const Task& task,
                 const CostModel& model);
// The plans of these task orders, costed from the agents' current poses.
[[nodiscard]] Allocation cost_orders(const Problem& problem, const CostModel& model,
                                     const TaskOrders& orders);

}  // namespace csl::ccs
