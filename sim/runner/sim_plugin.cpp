#include "sim/runner/sim_plugin.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <ostream>

#include "runtime/core/export.h"
#include "runtime/engine/atomic_file.h"
#include "runtime/engine/engine.h"
#include "sim/fleet/kml.h"
#include "sim/runner/fleet_port.h"
#include "sim/runner/stop_predicate.h"
#include "sim/runner/summary.h"

namespace csl::sim_runner {

struct SimPlugin::Options {
  bool sim = false;
  std::string fleet;
  std::vector<std::string> patches, joins, leaves;
  std::string ccs = "distributed";
  std::string allocator = "greedy";
  double loss = 0;
  int latency = 1;
  std::uint64_t seed = 1;
  bool realtime = false;
  std::optional<double> turn_radius;
  double resource_period = 1.0;
};

SimPlugin::SimPlugin() : o_(std::make_unique<Options>()) {}
SimPlugin::~SimPlugin() = default;

bool SimPlugin::selected() const { return o_->sim; }

std::optional<runtime::ClockKind> SimPlugin::clock_kind() const {
  return o_->realtime ? runtime::ClockKind::Wall : runtime::ClockKind::Simulated;
}

void SimPlugin::add_options(CLI::App& app) {
  auto* sim = app.add_option_group("Simulator", "The simulated fleet and its CCS (--sim)");
  sim->add_flag("--sim", o_->sim, "Run against the simulated fleet (needs --fleet)");
  sim->add_option("--fleet", o_->fleet,
                  "The fleet: a Resource_State document, one RESOURCE per vehicle (id, lat, "
                  "lon, alt, yaw, velocity); see docs/SIMULATOR.md");
  sim->add_option("--patch", o_->patches,
                  "T:FILE: write FILE into the RPL folder as the next N.xml at simulated "
                  "time T (repeatable)");
  sim->add_option("--ccs", o_->ccs, "distributed (each vehicle bids, over a lossy network) or "
                                   "centralised (one greedy re-planner)")
      ->check(CLI::IsMember({"distributed", "centralised"}))
      ->default_val("distributed");
  sim->add_option("--allocator", o_->allocator,
                  "Centralised CCS: greedy (the paper's multi-step greedy) or improved (greedy "
                  "then local search, sim/ccs/local_search.h)")
      ->check(CLI::IsMember({"greedy", "improved"}))
      ->default_val("greedy");
  sim->add_option("--loss", o_->loss, "Distributed CCS: probability a message is lost")
      ->check(CLI::Range(0.0, 0.95))
      ->default_val(0);
  sim->add_option("--latency", o_->latency, "Distributed CCS: message delay in rounds (one "
                                           "round per cycle)")
      ->check(CLI::Range(1, 1000))
      ->default_val(1);
  sim->add_option("--seed", o_->seed, "Seed of the network's random losses")->default_val(1);
  sim->add_flag("--realtime", o_->realtime,
                "Pace the run by the wall clock (default: as fast as possible)");
  sim->add_option("--vehicle-joins", o_->joins,
                  "T:ID:LAT:LON:YAW[:SPEED]: a vehicle appears at time T (repeatable)");
  sim->add_option("--vehicle-leaves", o_->leaves,
                  "T:ID: the vehicle stops flying and answering at time T (repeatable)");
  sim->add_option("--turn-radius", o_->turn_radius,
                  "Minimum turn radius of every vehicle, metres (default: from its speed, "
                  "100 m at 20 m/s)")
      ->check(CLI::Range(kTurnRadiusRange.low, kTurnRadiusRange.high));
  sim->add_option("--resource-period", o_->resource_period,
                  "Seconds between Resource_State reports to the engine")
      ->check(CLI::PositiveNumber)
      ->default_val(1.0);
}

bool SimPlugin::parse_events(std::vector<TimedPatch>& patches, std::vector<FleetEvent>& events,
                             std::string& error) const {
  for (const std::string& p : o_->patches) {
    auto patch = parse_timed_patch(p, error);
    if (!patch) return false;
    patches.push_back(std::move(*patch));
  }
  for (const std::string& j : o_->joins) {
    auto e = parse_vehicle_joins(j, o_->turn_radius, error);
    if (!e) return false;
    events.push_back(std::move(*e));
  }
  for (const std::string& l : o_->leaves) {
    auto e = parse_vehicle_leaves(l, error);
    if (!e) return false;
    events.push_back(std::move(*e));
  }
  return true;
}

std::unique_ptr<runtime::CcsPort> SimPlugin::make(const tools::CcsContext& context,
                                                  std::string& error) {
  if (o_->fleet.empty()) {
    error = "cslrun: --sim needs --fleet FILE (a Resource_State document, docs/SIMULATOR.md)";
    return nullptr;
  }
  auto vehicles = read_fleet_file(o_->fleet, o_->turn_radius, error);
  if (!vehicles) return nullptr;
  FleetPortOptions options;
  if (!parse_events(options.patches, options.events, error)) {
    error = "cslrun: " + error;
    return nullptr;
  }
  options.vehicles = std::move(*vehicles);
  rpl_dir_ = context.rpl_dir;
  options.rpl_dir = rpl_dir_;
  options.resource_period = o_->resource_period;
  // One frame per run, at the first vehicle's position (docs/FLEET.md).
  sim::LocalFrame frame(options.vehicles.front().position.lat,
                        options.vehicles.front().position.lon, 0);
  std::unique_ptr<Allocator> allocator;
  if (o_->ccs == "centralised") {
    ccs::CcsOptions ccs_options;
    if (o_->allocator == "improved") {
      ccs_options.allocator = ccs::AllocatorKind::Improved;
      ccs_options.hysteresis.relative = 0.01;  // re-planned on changes only: less noise
    }
    allocator = make_centralised_allocator(frame, ccs_options);
  } else {
    DistributedOptions d;
    d.network.loss = o_->loss;
    d.network.latency_rounds = o_->latency;
    d.network.seed = o_->seed;
    d.network.round_seconds = context.period;
    allocator = make_distributed_allocator(d);
  }
  auto port = std::make_unique<FleetPort>(std::move(frame), std::move(allocator), std::move(options));
  port_ = port.get();
  out_dir_ = context.out_dir;
  period_ = context.period;
  started_ = std::chrono::steady_clock::now();
  return port;
}

bool SimPlugin::done(const runtime::Engine& engine) {
  if (port_ == nullptr) return false;
  if (port_->pending()) return false;
  // A patch a user has put in the folder, not yet read, keeps the run going.
  if (std::filesystem::exists(std::filesystem::path(rpl_dir_) /
                              fmt::format("{}.xml", engine.next_rpl()))) {
    return false;
  }
  const double now = runtime::cycle_time(engine.next_cycle() - 1, period_);
  return quiescent(engine.state(), now, {!port_->fleet().vehicles().empty()});
}

bool SimPlugin::failed() const { return port_ != nullptr && !port_->error().empty(); }

bool SimPlugin::after_run(runtime::Engine& engine, std::ostream& out, std::string& error) {
  if (port_ == nullptr) return true;
  if (!port_->error().empty()) {
    error = port_->error();
    return false;
  }
  const double now = runtime::cycle_time(std::max<std::int64_t>(engine.next_cycle() - 1, 0), period_);
  const ir::TaskState tasks = runtime::task_state(engine.state(), now);
  const std::string kml = sim::write_kml(port_->tracks(), sim::kml_tasks(tasks), "CSL simulation");
  auto history = read_task_history(engine.journal().database(), error);
  if (!history) return false;
  RunFacts facts;
  facts.end_time = now;
  facts.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  facts.allocator = port_->allocator().describe();
  const std::string summary = format_summary(summarise_tasks(*history), *port_, facts);
  const std::filesystem::path dir(out_dir_);
  for (const auto& [name, text] : {std::pair{"tracks.kml", &kml}, std::pair{"summary.txt", &summary}}) {
    runtime::WriteResult written =
        runtime::write_file_atomic((dir / name).string(), *text, runtime::SyncMode::None);
    if (!written.ok) {
      error = written.error;
      return false;
    }
  }
  out << summary;
  return true;
}

std::unique_ptr<tools::CcsPlugin> make_sim_plugin() { return std::make_unique<SimPlugin>(); }

}  // namespace csl::sim_runner
