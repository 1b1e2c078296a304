#pragma once
// Allocation quality per batch (issue 5, item 4): the batch's visit points allocated at
// once to the vehicles at their poses when the batch starts, by the multi-step greedy
// (the paper's allocator) and by the improved allocator (sim/ccs/local_search.h), each
// costed with DubinsCostModel, i.e. what the vehicles fly; compared with
//   - the fleet-model optimum (sim/ccs/fleet_optimum.h: every assignment and order, costed as
//     the vehicles fly them), which no allocator can beat;
//   - the exact Dubins optimum (sim/ccs/exact_dubins.h: intermediate headings on a grid
//     of H, the last free), and
//   - the exact point-mass optimum (sim/ccs/exact.h: straight lines, the paper's
//     "point-mass modelled optimal solution"), a lower bound no vehicle can fly.
// and by the distributed protocol (sim/ccs/distributed.h) actually run over a simulated
// network with the run's loss and latency, until every vehicle agrees;
// "Completion time" is the makespan: when the batch's last task is done (seconds).
// The equal-terms columns cost greedy and improved on the exact solver's own heading grid
// (HeadingGridDubinsCostModel(H)), where the exact is provably never worse.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "experiment/stats.h"
#include "experiment/workload.h"
#include "sim/ccs/network.h"
#include "sim/ccs/problem.h"
#include "sim/ccs/protocol_agent.h"

namespace csl::experiment {

struct BatchProblem {
  int batch = 0;
  ccs::Problem problem;
  std::uint64_t seed = 0;  // of the workload it comes from
};

// The batches as allocation problems without the engine: the vehicles start a batch where
// the greedy plan of the previous batch left them (idle vehicles stay put).
[[nodiscard]] std::vector<BatchProblem> chained_problems(const Workload& workload);

struct QualityOptions {
  int headings = 16;  // of the exact Dubins solver and the equal-terms model
  // The distributed protocol, run on each batch over a simulated network (the run's
  // --loss and --latency; the seed is the network's seed + 1000 x the workload's seed +
  // the batch index).
  ccs::ProtocolOptions protocol;
  ccs::NetworkOptions network;
  int max_rounds = 400;  // a batch not converged by then counts as not converged
};

struct AllocatorOutcome {
  double makespan = 0;     // seconds, DubinsCostModel
  double grid_makespan = 0;// seconds, HeadingGridDubinsCostModel(H) (equal terms)
  double total_metres = 0;
  double compute_ms = 0;   // wall clock, this allocation (Dubins model)
};

struct DistributedOutcome {
  AllocatorOutcome allocation;    // the agreed plans, costed (grid: not computed, 0)
  bool converged = false;
  int rounds = 0;                 // protocol rounds until every agent agreed
  std::size_t messages = 0;       // deliveries (one per message and recipient), lost included
  std::size_t lost = 0;
};

struct QualityRow {
  int batch = 0;
  int tasks = 0;
  AllocatorOutcome greedy, improved;
  DistributedOutcome distributed;
  std::optional<double> fleet_optimum;     // makespan, seconds (sim/ccs/fleet_optimum.h)
  bool fleet_optimum_proven = false;
  double fleet_optimum_ms = 0;
  std::optional<double> exact_dubins;      // makespan, seconds
  std::optional<double> exact_point_mass;  // makespan, seconds
  double exact_ms = 0;
};

// Ratios of one allocator over the batches that have tasks and an exact value.
struct RatioSummary {
  Summary to_fleet_optimum;  // makespan / fleet-model optimum
  Summary to_exact;        // makespan / exact Dubins makespan
  Summary to_point_mass;   // makespan / point-mass optimum
  Summary equal_terms;     // grid makespan / exact Dubins makespan (>= 1 by construction)
  Summary compute_ms;
};
struct QualitySummary {
  int batches = 0;  // counted (with tasks and an exact value)
  RatioSummary greedy, improved, distributed;
  Summary distributed_rounds, distributed_messages;
  int distributed_unconverged = 0;
  double loss = 0;
  int latency_rounds = 1;
  Summary exact_ms;
  Summary fleet_optimum_ms;
  int unproven = 0;  // batches whose fleet optimum search hit its evaluation budget
  int improved_better = 0;  // batches where improved < greedy by > 1e-9 relative
};

// progress(done, total) after each batch, may be empty.
[[nodiscard]] std::vector<QualityRow> run_quality(
    const std::vector<BatchProblem>& problems, const QualityOptions& options,
    const std::function<void(int, int)>& progress = {});
[[nodiscard]] QualitySummary summarise_quality(const std::vector<QualityRow>& rows,
                                               const QualityOptions& options = {});

}  // namespace csl::experiment
