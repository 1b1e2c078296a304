#pragma once
// The Dubins cost models (need csl_sim_geometry).
#include "sim/ccs/cost_model.h"

namespace csl::ccs {

// What the vehicles fly: sim::task_cost with the agent's turn radius (the same function
// the fleet uses, so plans and flights agree). Cost = approach + execution metres.
class DubinsCostModel final : public CostModel {
 public:
  [[nodiscard]] StepCost append(const Agent& agent, const sim::Pose& from,
                                const sim::TaskGeometry& task) const override;
  // Visit point: the straight line to it (a Dubins path is never shorter); visit line and
  // sweep area: travel_cost_lower_bound (lower_bound.h: approach and execution); others: 0.
  [[nodiscard]] double lower_bound(const Agent& agent, const sim::Pose& from,
                                   const sim::TaskGeometry& task) const override;
};

// Dubins with the arrival heading at a visit point restricted to `headings` evenly
// spaced values (k * 2*pi / headings): the space the exact Dubins solver searches, so
// greedy and exact can be compared on equal terms. Other kinds: as DubinsCostModel.
class HeadingGridDubinsCostModel final : public CostModel {
 public:
  explicit HeadingGridDubinsCostModel(int headings) : headings_(headings < 1 ? 1 : headings) {}
  [[nodiscard]] StepCost append(const Agent& agent, const sim::Pose& from,
                                const sim::TaskGeometry& task) const override;

 private:
  int headings_;
};

}  // namespace csl::ccs
