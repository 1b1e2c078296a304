#pragma once
// The timing estimate of the pre-patch check (analysis/timing.h) from the fleet: how long
// the open travel tasks of a state would take, as the CCS's multi-step greedy would
// allocate them to the vehicles of a fleet file (Dubins costs, the makespan). Track tasks
// never end by themselves, so they are left out; with no vehicles there is no estimate.
#include <optional>
#include <vector>

#include "analysis/timing.h"
#include "sim/runner/sim_inputs.h"

namespace csl::sim_runner {

class FleetTimingEstimator final : public analysis::TimingEstimator {
 public:
  explicit FleetTimingEstimator(std::vector<VehicleSpec> vehicles)
      : vehicles_(std::move(vehicles)) {}
  std::optional<double> seconds_to_finish(const runtime::CslState& state) override;

 private:
  std::vector<VehicleSpec> vehicles_;
};

}  // namespace csl::sim_runner
