#pragma once
// The simulated fleet's cslrun plugin (tools/cslrun/ccs_plugin.h): `--sim --fleet FILE
// [--patch T:FILE]... [--ccs centralised|distributed] [--loss P] [--latency N] [--seed N]
// [--realtime] [--vehicle-joins ...] [--vehicle-leaves ...]`. It builds the FleetPort,
// says when a run is done (--until done), and after the run writes tracks.kml and
// summary.txt into --out and prints the summary. docs/SIMULATOR.md.
#include <chrono>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "runtime/engine/clock.h"
#include "runtime/engine/engine.h"
#include "tools/cslrun/ccs_plugin.h"

namespace csl::sim_runner {

class FleetPort;
struct TimedPatch;
struct FleetEvent;

class SimPlugin final : public tools::CcsPlugin {
 public:
  SimPlugin();
  ~SimPlugin() override;

  void add_options(CLI::App& app) override;
  [[nodiscard]] bool selected() const override;
  [[nodiscard]] std::string name() const override { return "--sim"; }
  std::unique_ptr<runtime::CcsPort> make(const tools::CcsContext& context,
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
  // the timed patches (--patch), and that the fleet cannot resume a journaled run.
  void configure(runtime::EngineConfig& config) const override;
  // The port made by make() (owned by the caller), for tests.
  [[nodiscard]] const FleetPort* port() const { return port_; }

 private:
  struct Options;
  bool parse_events(std::vector<TimedPatch>& patches, std::vector<FleetEvent>& events,
                    std::string& error) const;

  std::unique_ptr<Options> o_;
  FleetPort* port_ = nullptr;  // alive from make() until the caller drops the port
  std::vector<runtime::TimedPatch> timed_patches_;
  std::string out_dir_, rpl_dir_;
  double period_ = 0;
  std::chrono::steady_clock::time_point started_;
};

std::unique_ptr<tools::CcsPlugin> make_sim_plugin();

}  // namespace csl::sim_runner
