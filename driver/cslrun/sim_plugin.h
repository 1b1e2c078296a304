#pragma once
// The simulated fleet's cslrun plugin (ccs_plugin.h): `--sim [--fleet FILE | --vehicles N]
// [--patch T:FILE]... [--ccs centralised|distributed] [--loss P] [--latency N] [--seed N]
// [--realtime] [--vehicle-joins ...] [--vehicle-leaves ...] [--target NAME:LAT:LON]...
// [--sensor-radius M]`. It builds the FleetPort
// (sim/runner/fleet_port.h; without --fleet, the default fleet of sim/runner/default_fleet.h
// near the initial controller), says when a run is done (--until done), and after the run
// writes tracks.kml and summary.txt into --out and prints the summary. docs/SIMULATOR.md.
#include <chrono>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "runtime/engine/clock.h"
#include "driver/cslrun/ccs_plugin.h"
#include "runtime/engine/engine.h"

namespace csl::sim_runner {
class FleetPort;
struct TimedPatch;
struct FleetEvent;
struct VehicleSpec;
}  // namespace csl::sim_runner

namespace csl::driver {

class SimPlugin final : public CcsPlugin {
 public:
  SimPlugin();
  ~SimPlugin() override;

  void add_options(CLI::App& app) override;
  [[nodiscard]] bool selected() const override;
  [[nodiscard]] std::string name() const override { return "--sim"; }
  std::unique_ptr<runtime::CcsPort> make(const CcsContext& context,
                                         std::string& error) override;

  // The run hooks, called by cslrun:
  // the clock a run uses unless told otherwise: simulated, or wall with --realtime;
  [[nodiscard]] std::optional<runtime::ClockKind> clock_kind() const override;
  [[nodiscard]] bool can_end_run() const override { return true; }
  // after each cycle: true when nothing more can happen by itself (--until done);
  bool done(const runtime::Engine& engine) override;
  // after each cycle: the run must stop on an error (after_run reports it);
  [[nodiscard]] bool failed() const override;
  // after the run: tracks.kml and summary.txt in --out, the summary on `out`.
  bool after_run(runtime::Engine& engine, std::ostream& out, std::string& error) override;
  // the timed patches (--patch), the targets as a signal source, and the fleet's setup
  // (a restart with another is refused; with the same one the fleet resumes by replay).
  void configure(runtime::EngineConfig& config) const override;
  // The port made by make() (owned by the caller), for tests.
  [[nodiscard]] const sim_runner::FleetPort* port() const { return port_; }

 private:
  struct Options;
  bool parse_events(std::vector<sim_runner::TimedPatch>& patches,
                    std::vector<sim_runner::FleetEvent>& events, std::string& error) const;
  std::optional<std::vector<sim_runner::VehicleSpec>> vehicles(const CcsContext& context,
                                                               std::string& error) const;

  class FleetSignals;

  std::unique_ptr<Options> o_;
  std::unique_ptr<FleetSignals> signals_;  // --target: the targets the vehicles can see
  sim_runner::FleetPort* port_ = nullptr;  // alive from make() until the caller drops the port
  std::vector<runtime::TimedPatch> timed_patches_;
  std::map<std::string, std::string> setup_;  // EngineConfig::port_setup
  std::string out_dir_, rpl_dir_;
  double period_ = 0;
  std::chrono::steady_clock::time_point started_;
};

std::unique_ptr<CcsPlugin> make_sim_plugin();

}  // namespace csl::driver
