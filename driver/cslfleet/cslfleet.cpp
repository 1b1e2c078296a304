#include "driver/cslfleet/cslfleet.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <map>
#include <ostream>
#include <thread>
#include <vector>

#include "dds/config.h"
#include "dds/topics.h"
#include "driver/child_process.h"
#include "driver/command_line.h"
#include "driver/cslfleet/signal_command.h"
#include "sim/runner/sim_inputs.h"

namespace csl::driver {
namespace {

struct Options {
  std::string fleet;
  int domain = 0;
  double speed = 1;
  double drop = 0;
  double lease = dds::kDefaultLeaseSeconds;
  std::optional<double> turn_radius;
  std::optional<std::string> config;
  std::string vehicle_program;
  std::string allocator = "improved";
  bool quiet = false;
};

std::vector<std::string> vehicle_args(const Options& o, const sim_runner::VehicleSpec& v) {
  std::vector<std::string> args = {
      o.vehicle_program,      "--id",     v.id,
      "--lat",                fmt::format("{:.12g}", v.position.lat),
      "--lon",                fmt::format("{:.12g}", v.position.lon),
      "--alt",                fmt::format("{:.12g}", v.position.alt),
      "--yaw",                fmt::format("{:.12g}", v.yaw_degrees),
      "--velocity",           fmt::format("{:.12g}", v.params.speed),
      "--turn-radius",        fmt::format("{:.12g}", v.params.turn_radius),
      "--domain",             std::to_string(o.domain),
      "--speed",              fmt::format("{:.12g}", o.speed),
      "--drop",               fmt::format("{:.12g}", o.drop),
      "--lease",              fmt::format("{:.12g}", o.lease),
      "--allocator",          o.allocator};
  if (o.config) {
    args.push_back("--dds-config");
    args.push_back(*o.config);
  }
  if (o.quiet) args.push_back("--quiet");
  args.push_back("--exit-with-parent");
  return args;
}

}  // namespace

int run_cslfleet(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
                 const std::atomic<bool>& stop, const std::string& vehicle_program) {
  CLI::App app{"cslfleet: start and watch one cslvehicle process per vehicle of a fleet; "
               "publish external signals"};
  app.require_subcommand(1);
  Options o;
  o.vehicle_program = vehicle_program;
  auto* up = app.add_subcommand("up", "Start the fleet's vehicles; stop them on SIGINT/SIGTERM");
  up->add_option("--fleet", o.fleet, "The fleet: a Resource_State document, one RESOURCE per "
                                     "vehicle (docs/SIMULATOR.md)")
      ->required()
      ->check(CLI::ExistingFile);
  up->add_option("--domain", o.domain, "DDS domain id")
      ->default_val(0)
      ->check(CLI::Range(0, dds::kMaxDomainId));
  up->add_option("--speed", o.speed, "Simulated seconds per wall second")
      ->default_val(1)
      ->check(number_in(0.01, 1000));
  up->add_option("--drop", o.drop, "Test knob: each vehicle drops received samples with this "
                                   "probability")
      ->default_val(0)
      ->check(number_in(0, 0.95));
  up->add_option("--lease", o.lease, "Heartbeat lease, wall seconds")
      ->default_val(dds::kDefaultLeaseSeconds)
      ->check(number_in(0.05, 3600));
  up->add_option("--turn-radius", o.turn_radius, "Minimum turn radius of every vehicle, metres")
      ->check(number_in(sim_runner::kTurnRadiusRange.low, sim_runner::kTurnRadiusRange.high));
  up->add_option("--dds-config", o.config, "CycloneDDS XML configuration")
      ->check(CLI::ExistingFile);
  up->add_option("--cslvehicle", o.vehicle_program, "The cslvehicle program to start")
      ->check(CLI::ExistingFile);
  up->add_option("--allocator", o.allocator,
                 "The vehicles' distributed protocol: improved (plan consensus, the default) "
                 "or greedy (the paper's); docs/DDS.md, \"Allocators\"")
      ->check(CLI::IsMember({"greedy", "improved"}))
      ->default_val("improved");
  up->add_flag("--quiet,-q", o.quiet, "Vehicles print no status lines");
  SignalCommand signal_command;
  signal_command.add_to(app);
  bool with_parent = false;
  up->add_flag("--exit-with-parent", with_parent,
               "Stop (as on SIGTERM) when the process that started this one ends (cslexp "
               "passes it)");
  if (auto code = parse_command_line(app, argc, argv, out, err)) return *code;
  if (signal_command.chosen()) return signal_command.run(out, err);
  if (with_parent && !exit_with_parent()) {
    err << "cslfleet: the process that started it has ended\n";
    return kExitErrors;
  }

  std::string error;
  auto fleet = sim_runner::read_fleet_file(o.fleet, o.turn_radius, error);
  if (!fleet) {
    err << error << '\n';
    return kExitErrors;
  }
  std::map<pid_t, std::string> running;
  const auto stop_all = [&](int signal) {
    for (const auto& [pid, id] : running) ::kill(pid, signal);
  };
  for (const sim_runner::VehicleSpec& v : *fleet) {
    const pid_t pid = spawn_program(vehicle_args(o, v), "", error);
    if (pid < 0) {
      err << "cslfleet: " << v.id << ": " << error << '\n';
      stop_all(SIGTERM);
      for (const auto& [p, id] : running) waitpid(p, nullptr, 0);
      return kExitErrors;
    }
    running[pid] = v.id;
    out << fmt::format("cslfleet: {} started, pid {}\n", v.id, pid) << std::flush;
  }
  out << fmt::format("cslfleet: {} vehicles up in domain {}\n", running.size(), o.domain)
      << std::flush;
  const auto reap = [&](bool report) {
    for (;;) {
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      if (pid <= 0) return;
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      if (report) {
        out << fmt::format("cslfleet: {} (pid {}) {}; not restarted\n", it->second, pid,
                           describe_exit(status))
            << std::flush;
      }
      running.erase(it);
    }
  };
  while (!stop.load() && !running.empty()) {
    reap(true);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (running.empty()) {
    err << "cslfleet: every vehicle has stopped\n";
    return kExitErrors;
  }
  out << fmt::format("cslfleet: stopping {} vehicles\n", running.size()) << std::flush;
  stop_all(SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!running.empty() && std::chrono::steady_clock::now() < deadline) {
    reap(false);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  stop_all(SIGKILL);
  for (const auto& [pid, id] : running) waitpid(pid, nullptr, 0);
  return kExitOk;
}

}  // namespace csl::driver
