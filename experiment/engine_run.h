#pragma once
// The experiment through the real system (issue 5, items 1 and 2): the engine
// (runtime/engine) against the simulated fleet as its CCS port (sim/runner/fleet_port.h),
// every mission submitted as an RPL file into the RPL folder at its arrival time
// (RplFolder::submit, the writer's side of the folder protocol), and the three times of
// each mission taken from the engine's journal (task_events: its creation by the patch,
// which the engine publishes to the CCS in the same cycle; its first assignment; done).
//
// Simulated time: the engine's nominal cycle times (period 0.25 s), the clock the fleet
// flies by. A mission arriving at t is written before the first cycle at or after t; the
// engine reads at most one file per cycle. Batches run back to back: a batch starts at the
// first cycle after every mission of the previous one is done; the vehicles stay where
// they are.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "experiment/quality.h"
#include "experiment/workload.h"
#include "runtime/engine/ccs_port.h"
#include "sim/ccs/local_search.h"
#include "sim/runner/allocator.h"
#include "sim/runner/sim_inputs.h"

namespace csl::experiment {

struct MissionRecord {
  int batch = 0;
  std::string task;
  std::string mission;
  int patch = 0;           // N of N.xml
  double submitted = 0;    // simulated seconds: the arrival, when N.xml appeared
  double published = 0;    // the engine applied the patch and published the new task
  double assigned = 0;     // first assignment by the CCS
  double done = 0;
  std::string agent;       // who did it
  int assignments = 0;     // re-allocations count
  double patch_cycle_ms = 0;  // wall clock of the engine cycle that applied the patch
  [[nodiscard]] double csl_seconds() const { return published - submitted; }
  [[nodiscard]] double allocation_seconds() const { return assigned - published; }
  [[nodiscard]] double flying_seconds() const { return done - assigned; }
  [[nodiscard]] double total_seconds() const { return done - submitted; }
};

struct TrackSample {
  double time = 0;
  sim::Vec2 position;
};
struct VehicleTrack {
  std::string vehicle;
  std::vector<TrackSample> samples;  // local frame, one a second
};

struct BatchRecord {
  int batch = 0;
  double start = 0;  // simulated seconds
  double end = 0;    // the cycle in which its last mission was done
  BatchProblem problem;  // the vehicles' poses at the start and the batch's points
};

// Which CCS the fleet runs: the distributed protocol (the paper's CCS: every vehicle
// bids, the agreement takes network rounds), or the central Ccs facade with the greedy
// or the improved allocator (in-process: it assigns in the cycle that published).
enum class RunKind { Distributed, Greedy, Improved };
// The improved run's re-plan margin (ccs::HysteresisOptions::relative; the greedy keeps 5 %).
inline constexpr double kImprovedHysteresis = 0.01;
[[nodiscard]] std::string run_name(RunKind kind);  // "distributed", "greedy", "improved"

struct EngineRun {
  std::string allocator;  // run_name
  std::vector<MissionRecord> missions;
  std::vector<BatchRecord> batches;
  std::vector<VehicleTrack> tracks;
  std::int64_t cycles = 0;
  double simulated_seconds = 0;
  double wall_seconds = 0;
  double idle_cycle_us = 0;  // mean wall clock of a cycle that applied no patch
};

// A fleet outside the engine's process (cslexp table2 --transport dds, docs/EXPERIMENTS.md):
// vehicle processes that run the distributed CCS themselves, and the engine's CCS port
// to them. The run is then paced by the wall clock: cycle k runs at k x period / speed
// wall seconds from the start, and the batches' vehicle poses and the tracks are the
// fleet's Resource_State as the engine has it.
class ExternalFleet {
 public:
  virtual ~ExternalFleet() = default;
  [[nodiscard]] virtual runtime::CcsPort& port() = 0;
  [[nodiscard]] virtual double speed() const = 0;  // simulated seconds per wall second
  // Why the run cannot go on (a vehicle process ended or was lost), or empty.
  [[nodiscard]] virtual std::string error() = 0;
};
// Starts the fleet of these vehicles and returns once every vehicle has joined; nullptr
// and `error` when it cannot. `dir`: the run's folder (for the fleet's files and logs).
using ExternalFleetFactory = std::function<std::unique_ptr<ExternalFleet>(
    const std::vector<sim_runner::VehicleSpec>& vehicles, const std::string& dir,
    std::string& error)>;

struct EngineRunOptions {
  RunKind kind = RunKind::Greedy;
  // Set: the fleet is external (its CCS is the vehicles' own protocol; `kind` and
  // `distributed` are not used) and the run is named `external_name`.
  ExternalFleetFactory external;
  std::string external_name = "distributed-dds";
  sim_runner::DistributedOptions distributed;  // for RunKind::Distributed
  std::string dir;           // the run's folders: DIR/rpl, DIR/engine (emptied first)
  double period = 0.25;
  double max_batch_seconds = 4 * 3600;  // a batch not done by then is an error
  // Called about once per batch and at the end; may be empty.
  std::function<void(const std::string&)> progress;
};

[[nodiscard]] std::optional<EngineRun> run_engine_experiment(const Workload& workload,
                                                             const EngineRunOptions& options,
                                                             std::string& error);

}  // namespace csl::experiment
