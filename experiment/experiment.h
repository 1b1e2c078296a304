#pragma once
// The whole experiment (docs/EXPERIMENTS.md): the workload, one engine run per allocator,
// the allocation-quality study on the same batches, and the outputs in one folder:
//   report.txt                 Table II beside the paper's, the quality table (also printed)
//   missions.csv batches.csv   per mission: the three times; per batch: start and end
//   quality.csv                per batch: greedy, improved and the optima
//   figure13-trajectories.svg  an example batch: flown tracks and point-mass optimal routes
//   figure14-breakdown.svg     the time break-down, ours beside the paper's
// Without the engine (quality only) the batches are chained_problems(workload), pooled over
// `seeds` consecutive seeds, and only report.txt, quality.csv, points.csv and starts.csv are
// written.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "experiment/engine_run.h"
#include "experiment/workload.h"

namespace csl::experiment {

struct ExperimentOptions {
  WorkloadOptions workload;
  std::vector<RunKind> runs = {RunKind::Distributed, RunKind::Greedy, RunKind::Improved};
  sim_runner::DistributedOptions distributed;  // network of the distributed run
  // Set: one engine run instead of `runs`, with the fleet outside the process
  // (cslexp table2 --transport dds; engine_run.h), named `external_name`.
  ExternalFleetFactory external;
  std::string external_name = "distributed-dds";
  std::string out_dir;
  // The engine runs' folders (DIR/run-NAME/rpl, DIR/run-NAME/engine), kept; empty: a
  // scratch folder in /dev/shm (else the temp folder), removed at the end.
  std::string work_dir;
  int headings = 16;                 // of the exact Dubins solver
  std::optional<int> example_batch;  // 1-based; default: the batch with the most missions
  bool engine = true;                // false: the allocation-quality study only
  int seeds = 1;                     // quality only: seeds seed .. seed + seeds - 1
  std::function<void(const std::string&)> progress;  // may be empty
};

struct ExperimentResult {
  std::string report;               // what report.txt holds
  std::vector<std::string> files;   // written
};

[[nodiscard]] std::optional<ExperimentResult> run_experiment(const ExperimentOptions& options,
                                                             std::string& error);

}  // namespace csl::experiment
