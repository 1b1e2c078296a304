#pragma once
// The timing estimate of the pre-patch check comes from outside the analysis: the
// fleet's allocator (sim/) implements this interface; the analysis never depends on sim.
#include <optional>

#include "runtime/core/csl_state.h"

namespace csl::analysis {

class TimingEstimator {
 public:
  virtual ~TimingEstimator() = default;
  // Seconds until every open task of the state is done (as the allocator plans it), or
  // nothing when it cannot say (no vehicles, a TRACK task that never ends, ...).
  virtual std::optional<double> seconds_to_finish(const runtime::CslState& state) = 0;
};

}  // namespace csl::analysis
