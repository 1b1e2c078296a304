#include "driver/cslrun/sim_plugin.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <filesystem>
#include <limits>
#include <ostream>
#include <utility>

#include "driver/command_line.h"
#include "frontend/load.h"
#include "runtime/core/export.h"
#include "runtime/engine/atomic_file.h"
#include "runtime/engine/engine.h"
#include "sim/fleet/kml.h"
#include "sim/fleet/targets.h"
#include "sim/runner/default_fleet.h"
#include "sim/runner/fleet_port.h"
#include "sim/runner/stop_predicate.h"
#include "sim/runner/summary.h"
#include "support/diagnostic_printer.h"
#include "support/numbers.h"

namespace csl::driver {

using sim_runner::FleetEvent;
using sim_runner::FleetPort;
using sim_runner::TimedPatch;
using sim_runner::VehicleSpec;

struct SimPlugin::Options {
  bool sim = false;
  std::string fleet;
  std::optional<int> vehicles;
  std::vector<std::string> patches, joins, leaves;
  std::string ccs = "distributed";
  std::string allocator;  // empty: improved (distributed) or greedy (centralised)
  double loss = 0;
  int latency = 1;
  std::uint64_t seed = 1;
  bool realtime = false;
  std::optional<double> turn_radius;
  double resource_period = 1.0;
  std::vector<std::string> targets;
  double sensor_radius = sim::kDefaultSensorRadius;
};

// The targets as a signal source (runtime/engine/signal_source.h): the sensor looks where
// the vehicles are after every cycle (FleetPort::on_flown) and when the engine polls.
// Each sighting's key is the target as given (NAME:LAT:LON): on a restart the replayed
// fleet sees the targets again, and resume() drops the sightings already delivered.
class SimPlugin::FleetSignals final : public runtime::SignalSource {
 public:
  FleetSignals(std::vector<sim::Target> targets, double radius) : sensor_(std::move(targets), radius) {}
  [[nodiscard]] std::string name() const override { return "fleet"; }
  void look(const sim::Fleet& fleet) {
    for (sim::Sighting& s : sensor_.look(fleet)) {
      pending_.push_back(runtime::SignalUpdate{
          s.target, true, runtime::GeoPoint{s.position.lat, s.position.lon}, "fleet:" + s.vehicle,
          fmt::format("{}:{}:{}", s.target, format_number(s.position.lat),
                      format_number(s.position.lon))});
    }
  }
  // Sightings are delivered in order, so for each signal every pending one up to the
  // last delivered (its key) was delivered before the restart.
  void resume(const std::map<std::string, std::string>& last_keys) override {
    std::map<std::string, std::size_t> delivered;  // signal -> pending ones delivered
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      const auto key = last_keys.find(pending_[i].name);
      if (key != last_keys.end() && key->second == pending_[i].key) {
        delivered[pending_[i].name] = i + 1;
      }
    }
    std::vector<runtime::SignalUpdate> left;
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      const auto d = delivered.find(pending_[i].name);
      if (d == delivered.end() || i >= d->second) left.push_back(std::move(pending_[i]));
    }
    pending_ = std::move(left);
  }
  std::vector<runtime::SignalUpdate> poll(double now) override {
    (void)now;
    if (port_ != nullptr) look(port_->fleet());
    return std::exchange(pending_, {});
  }
  [[nodiscard]] bool pending() const { return !pending_.empty(); }
  void attach(const FleetPort* port) { port_ = port; }

 private:
  sim::TargetSensor sensor_;
  const FleetPort* port_ = nullptr;
  std::vector<runtime::SignalUpdate> pending_;
};

namespace {

// A vehicle as the journal's setup keeps it: every number that decides how it flies.
std::string describe(const VehicleSpec& v) {
  return fmt::format("{} {} {} {} {} {} {}", v.id, format_number(v.position.lat),
                     format_number(v.position.lon), format_number(v.position.alt),
                     format_number(v.yaw_degrees), format_number(v.params.speed),
                     format_number(v.params.turn_radius));
}

}  // namespace

SimPlugin::SimPlugin() : o_(std::make_unique<Options>()) {}
SimPlugin::~SimPlugin() = default;

bool SimPlugin::selected() const { return o_->sim; }

std::optional<runtime::ClockKind> SimPlugin::clock_kind() const {
  return o_->realtime ? runtime::ClockKind::Wall : runtime::ClockKind::Simulated;
}

void SimPlugin::add_options(CLI::App& app) {
  auto* sim = app.add_option_group("Simulator", "The simulated fleet and its CCS (--sim)");
  sim->add_flag("--sim", o_->sim, "Run against the simulated fleet");
  auto* fleet = sim->add_option("--fleet", o_->fleet,
                                "The fleet: a Resource_State document, one RESOURCE per vehicle "
                                "(id, lat, lon, alt, yaw, velocity); see docs/SIMULATOR.md. "
                                "Default: a fleet of --vehicles vehicles near the mission");
  sim->add_option("--vehicles", o_->vehicles,
                  fmt::format("Without --fleet: the size of the default fleet, placed {} km "
                              "south-west of the centre of the mission's points (default {})",
                              sim_runner::kDefaultFleetDistance / 1000,
                              sim_runner::kDefaultFleetSize))
      ->check(CLI::Range(1, sim_runner::kMaxDefaultFleetSize))
      ->excludes(fleet);
  sim->add_option("--patch", o_->patches,
                  "T:FILE: write FILE into the RPL folder as the next N.xml at simulated "
                  "time T (repeatable)");
  sim->add_option("--ccs", o_->ccs, "distributed (each vehicle bids, over a lossy network) or "
                                   "centralised (one greedy re-planner)")
      ->check(CLI::IsMember({"distributed", "centralised"}))
      ->default_val("distributed");
  sim->add_option("--allocator", o_->allocator,
                  "greedy (the paper's multi-step greedy; distributed: a consensus on its "
                  "steps) or improved (greedy, local search, exact where it fits; "
                  "distributed: plan consensus). Default: improved with --ccs distributed, "
                  "greedy with --ccs centralised")
      ->check(CLI::IsMember({"greedy", "improved"}));
  sim->add_option("--loss", o_->loss, "Distributed CCS: probability a message is lost")
      ->check(number_in(0, 0.95))
      ->default_val(0);
  sim->add_option("--latency", o_->latency, "Distributed CCS: message delay in rounds (one "
                                           "round per cycle)")
      ->check(CLI::Range(1, 1000))
      ->default_val(1);
  sim->add_option("--seed", o_->seed, "Seed of the network's random losses")
      ->default_val(1)
      ->check(whole_number_in(0, std::numeric_limits<std::uint64_t>::max()));
  sim->add_flag("--realtime", o_->realtime,
                "Pace the run by the wall clock (default: as fast as possible)");
  sim->add_option("--vehicle-joins", o_->joins,
                  "T:ID:LAT:LON:YAW[:SPEED]: a vehicle appears at time T (repeatable)");
  sim->add_option("--vehicle-leaves", o_->leaves,
                  "T:ID: the vehicle stops flying and answering at time T (repeatable)");
  sim->add_option("--turn-radius", o_->turn_radius,
                  "Minimum turn radius of every vehicle, metres (default: from its speed, "
                  "100 m at 20 m/s)")
      ->check(number_in(sim_runner::kTurnRadiusRange.low, sim_runner::kTurnRadiusRange.high));
  sim->add_option("--resource-period", o_->resource_period,
                  "Seconds between Resource_State reports to the engine")
      ->check(number_in(kMinPeriod, kMaxSeconds))
      ->default_val(1.0);
  sim->add_option("--target", o_->targets,
                  "NAME:LAT:LON: a target the vehicles can see: the first vehicle within "
                  "--sensor-radius of it raises signal NAME at its position (repeatable)");
  sim->add_option("--sensor-radius", o_->sensor_radius,
                  "How near a vehicle must come to see a target, metres")
      ->check(number_in(1, 100000))
      ->default_val(sim::kDefaultSensorRadius);
}

namespace {

// The times of --patch, --vehicle-joins and --vehicle-leaves have the bound of --until.
bool time_in_range(double time, const char* option, const std::string& argument,
                   std::string& error) {
  if (time <= kMaxSeconds) return true;
  error = fmt::format("{} {}: the time must be at most {:g} s", option, argument, kMaxSeconds);
  return false;
}

}  // namespace

bool SimPlugin::parse_events(std::vector<TimedPatch>& patches, std::vector<FleetEvent>& events,
                             std::string& error) const {
  for (const std::string& p : o_->patches) {
    auto patch = sim_runner::parse_timed_patch(p, error);
    if (!patch || !time_in_range(patch->time, "--patch", p, error)) return false;
    patches.push_back(std::move(*patch));
  }
  for (const std::string& j : o_->joins) {
    auto e = sim_runner::parse_vehicle_joins(j, o_->turn_radius, error);
    if (!e || !time_in_range(e->time, "--vehicle-joins", j, error)) return false;
    events.push_back(std::move(*e));
  }
  for (const std::string& l : o_->leaves) {
    auto e = sim_runner::parse_vehicle_leaves(l, error);
    if (!e || !time_in_range(e->time, "--vehicle-leaves", l, error)) return false;
    events.push_back(std::move(*e));
  }
  return true;
}

std::optional<std::vector<VehicleSpec>> SimPlugin::vehicles(const CcsContext& context,
                                                            std::string& error) const {
  if (!o_->fleet.empty()) return sim_runner::read_fleet_file(o_->fleet, o_->turn_radius, error);
  if (!context.initial_path) {
    error = "cslrun: --sim without --fleet places a default fleet near the mission: give the "
            "mission (cslrun --sim MISSION, or --initial MISSION) or --fleet FILE";
    return std::nullopt;
  }
  SourceManager sources;
  Diagnostics diags;
  std::optional<ast::Document> document = frontend::load(sources, *context.initial_path, diags);
  const auto* controller =
      document ? std::get_if<ast::MclDocument>(&document->body) : nullptr;
  if (controller == nullptr) {
    error = diagnostics_text(sources, diags) +
            fmt::format("cslrun: {}: not a controller (MCL) to fly", *context.initial_path);
    return std::nullopt;
  }
  const std::optional<sim::GeoPosition> centre = sim_runner::centre_of_points(*controller);
  if (!centre) {
    error = fmt::format("cslrun: --sim: {} has no mission with a position to place the default "
                        "fleet near; give --fleet FILE",
                        *context.initial_path);
    return std::nullopt;
  }
  return sim_runner::default_fleet(*centre, o_->vehicles.value_or(sim_runner::kDefaultFleetSize),
                                   o_->turn_radius);
}

std::unique_ptr<runtime::CcsPort> SimPlugin::make(const CcsContext& context,
                                                  std::string& error) {
  auto vehicles = this->vehicles(context, error);
  if (!vehicles) return nullptr;
  sim_runner::FleetPortOptions options;
  std::vector<TimedPatch> patches;
  if (!parse_events(patches, options.events, error)) {
    error = "cslrun: " + error;
    return nullptr;
  }
  // Timed patches are submitted by the engine's run loop (runtime/engine/timed_patches.h).
  timed_patches_.clear();
  for (TimedPatch& p : patches) {
    timed_patches_.push_back(runtime::TimedPatch{p.time, p.path, std::move(p.text)});
  }
  // What decides how the fleet flies: a restart with anything else is refused.
  setup_.clear();
  {
    std::vector<std::string> fleet, joins, leaves;
    for (const VehicleSpec& v : *vehicles) fleet.push_back(describe(v));
    for (const FleetEvent& e : options.events) {
      if (e.kind == FleetEvent::Kind::Join) {
        joins.push_back(format_number(e.time) + " " + describe(e.vehicle));
      } else {
        leaves.push_back(format_number(e.time) + " " + e.vehicle.id);
      }
    }
    setup_["the fleet (--fleet, --vehicles, --turn-radius)"] =
        fmt::format("{}", fmt::join(fleet, "; "));
    setup_["--vehicle-joins"] = fmt::format("{}", fmt::join(joins, "; "));
    setup_["--vehicle-leaves"] = fmt::format("{}", fmt::join(leaves, "; "));
    setup_["--ccs"] = o_->ccs;
    setup_["--allocator"] = !o_->allocator.empty() ? o_->allocator
                            : o_->ccs == "centralised" ? "greedy"
                                                       : "improved";
    setup_["--loss"] = format_number(o_->loss);
    setup_["--latency"] = std::to_string(o_->latency);
    setup_["--seed"] = std::to_string(o_->seed);
    setup_["--resource-period"] = format_number(o_->resource_period);
    setup_["--target"] = fmt::format("{}", fmt::join(o_->targets, " "));
    setup_["--sensor-radius"] = format_number(o_->sensor_radius);
  }
  options.vehicles = std::move(*vehicles);
  rpl_dir_ = context.rpl_dir;
  options.resource_period = o_->resource_period;
  // One frame per run, at the first vehicle's position (docs/FLEET.md).
  sim::LocalFrame frame(options.vehicles.front().position.lat,
                        options.vehicles.front().position.lon, 0);
  std::unique_ptr<sim_runner::Allocator> allocator;
  if (o_->ccs == "centralised") {
    ccs::CcsOptions ccs_options;
    if (o_->allocator == "improved") {
      ccs_options.allocator = ccs::AllocatorKind::Improved;
      ccs_options.hysteresis.relative = 0.01;  // re-planned on changes only: less noise
    }
    allocator = sim_runner::make_centralised_allocator(frame, ccs_options);
  } else {
    sim_runner::DistributedOptions d;
    if (o_->allocator == "greedy") d.protocol.allocator = ccs::AllocatorKind::Greedy;
    d.network.loss = o_->loss;
    d.network.latency_rounds = o_->latency;
    d.network.seed = o_->seed;
    d.network.round_seconds = context.period;
    allocator = sim_runner::make_distributed_allocator(d);
  }
  std::vector<sim::Target> targets;
  for (const std::string& t : o_->targets) {
    auto target = sim::parse_target(t, error);
    if (!target) {
      error = "cslrun: " + error;
      return nullptr;
    }
    targets.push_back(std::move(*target));
  }
  auto port = std::make_unique<FleetPort>(std::move(frame), std::move(allocator), std::move(options));
  port_ = port.get();
  signals_.reset();
  if (!targets.empty()) {
    signals_ = std::make_unique<FleetSignals>(std::move(targets), o_->sensor_radius);
    signals_->attach(port_);
    port_->on_flown([signals = signals_.get()](const sim::Fleet& fleet) { signals->look(fleet); });
  }
  out_dir_ = context.out_dir;
  period_ = context.period;
  started_ = std::chrono::steady_clock::now();
  return port;
}

bool SimPlugin::done(const runtime::Engine& engine) {
  if (port_ == nullptr) return false;
  if (port_->pending() || engine.timed_patches().pending()) return false;
  // A target seen in the last cycle (FleetPort::on_flown) is taken in by the next one.
  if (signals_ && signals_->pending()) return false;
  // A patch a user has put in the folder, not yet read, keeps the run going.
  std::error_code ec;  // an unreadable folder counts as empty: the engine reports it
  if (std::filesystem::exists(std::filesystem::path(rpl_dir_) /
                                  fmt::format("{}.xml", engine.next_rpl()),
                              ec)) {
    return false;
  }
  const double now = runtime::cycle_time(engine.next_cycle() - 1, period_);
  return sim_runner::quiescent(engine.state(), now, {!port_->fleet().vehicles().empty()});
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
  auto history = sim_runner::read_task_history(engine.journal().database(), error);
  if (!history) return false;
  sim_runner::RunFacts facts;
  facts.end_time = now;
  facts.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  facts.allocator = port_->allocator().describe();
  facts.patches = engine.timed_patches().submitted();
  const std::string summary =
      sim_runner::format_summary(sim_runner::summarise_tasks(*history), *port_, facts);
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

void SimPlugin::configure(runtime::EngineConfig& config) const {
  config.timed_patches = timed_patches_;
  if (signals_) config.signal_sources.push_back(signals_.get());
  // The fleet resumes by replaying the journaled run (FleetPort::resumes_by_replay), so
  // it must be the same fleet with the same options.
  config.port_setup = setup_;
}

std::unique_ptr<CcsPlugin> make_sim_plugin() { return std::make_unique<SimPlugin>(); }

}  // namespace csl::driver
