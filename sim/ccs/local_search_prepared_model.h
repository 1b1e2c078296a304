#pragma once
// The Dubins model's prices of visit lines and sweep areas with their executions computed
// once (docs/CCS.md, "A mixed workload"): what a line or sweep costs to fly does not depend
// on where the vehicle comes from, only its approach does, yet sim::task_cost builds the
// lanes and flies every way of a sweep at each call (a sweep of ten lanes: ~80 Dubins
// paths, against 4 approaches here). improved_allocate prices through it when its model is
// a DubinsCostModel; every price and end pose is the same double as DubinsCostModel's
// (the same ways in the same order, the same approach function, the same sum: tested),
// so the plans are the same, found sooner.
#include <unordered_map>
#include <utility>
#include <vector>

#include "sim/ccs/cost_model.h"
#include "sim/geometry/route.h"

namespace csl::ccs {

class PreparedTravelModel final : public CostModel {
 public:
  // Prepares the lines and sweeps of `problem` (by the address of their geometry there) for
  // each turn radius of its agents, when `base` is a DubinsCostModel; otherwise nothing.
  PreparedTravelModel(const Problem& problem, const CostModel& base);
  // Whether anything was prepared (else the caller may as well use the base model).
  [[nodiscard]] bool active() const { return !prepared_.empty(); }
  [[nodiscard]] StepCost append(const Agent& agent, const sim::Pose& from,
                                const sim::TaskGeometry& task) const override;
  [[nodiscard]] double lower_bound(const Agent& agent, const sim::Pose& from,
                                   const sim::TaskGeometry& task) const override {
    return base_.lower_bound(agent, from, task);
  }
  [[nodiscard]] double turn_radius(const Agent& agent) const override {
    return base_.turn_radius(agent);
  }

 private:
  struct Prepared {
    std::vector<sim::Route> ways;  // sim::task_route's candidates, in its order
    // (turn radius, each way's execution metres)
    std::vector<std::pair<double, std::vector<double>>> executions;
  };
  const CostModel& base_;
  std::unordered_map<const sim::TaskGeometry*, Prepared> prepared_;
};

}  // namespace csl::ccs
