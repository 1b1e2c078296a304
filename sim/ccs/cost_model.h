#pragma once
// The cost model the allocators are written against: what it costs an agent, whose plan
// ends at `from`, to append one more task, and where that leaves it. Injected, so the
// same greedy, re-planner, protocol and exact solvers run on Dubins paths (the real
// vehicles, sim/ccs/dubins_cost_model.h) or on straight lines (the paper's
// "point-mass modelled" comparison, below).
#include "sim/ccs/problem.h"

namespace csl::ccs {

struct StepCost {
  double cost = 0;  // metres: approach plus the task's own length
  sim::Pose end;    // the agent's pose when the step is complete
};

class CostModel {
 public:
  virtual ~CostModel() = default;
  [[nodiscard]] virtual StepCost append(const Agent& agent, const sim::Pose& from,
                                        const sim::TaskGeometry& task) const = 0;
  // A cheap value never above append(...).cost, which lets the greedy evaluate append
  // lazily (only for candidates that can still win). 0 is always correct.
  [[nodiscard]] virtual double lower_bound(const Agent& /*agent*/, const sim::Pose& /*from*/,
                                           const sim::TaskGeometry& /*task*/) const {
    return 0;
  }
  // The radius of the turns `agent` flies under this model (0: it turns on the spot), which
  // tells the search how much of a route is turns (tasks_spread_out, local_search.h).
  [[nodiscard]] virtual double turn_radius(const Agent& agent) const { return agent.turn_radius; }
};

// Straight lines, no turn dynamics, headings ignored:
//  approach  = |from - first point|;
//  execution = visit line: the polyline's length; sweep area: polygon area / lane width
//              (width, or kDefaultSweepWidth), the length of the lanes of a coverage;
//              every track task: 0 (it never ends by itself);
//  end       = visit line: its last point; every other kind: its first point (a point
//              mass sweeping an area is taken to finish where it started).
// The end never depends on `from`, which the exact point-mass solver relies on.
class PointMassCostModel final : public CostModel {
 public:
  static constexpr double kDefaultSweepWidth = 100;  // metres
  [[nodiscard]] StepCost append(const Agent& agent, const sim::Pose& from,
                                const sim::TaskGeometry& task) const override;
  [[nodiscard]] double lower_bound(const Agent& /*agent*/, const sim::Pose& from,
                                   const sim::TaskGeometry& task) const override {
    return task.points.empty() ? 0 : (task.points.front() - from.position).norm() * (1 - 1e-12);
  }
  [[nodiscard]] double turn_radius(const Agent& /*agent*/) const override { return 0; }
};

}  // namespace csl::ccs
