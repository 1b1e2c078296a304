#include "driver/cslvehicle/cslvehicle.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <ostream>

#include "dds/config.h"
#include "dds/topics.h"
#include "dds/vehicle_node.h"
#include "driver/child_process.h"
#include "driver/command_line.h"
#include "ir/state_vocabulary.h"
#include "sim/runner/sim_inputs.h"

namespace csl::driver {

int run_cslvehicle(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
                   const std::atomic<bool>& stop) {
  CLI::App app{"cslvehicle: one simulated vehicle as its own process, its side of the "
               "distributed CCS over DDS (docs/DDS.md)"};
  app.footer(fmt::format(
      "Exit status: 0 stopped by SIGINT/SIGTERM, 1 errors, 2 usage, {} another vehicle "
      "process, started earlier, uses this id on the domain (this one stops: docs/DDS.md, "
      "\"One process per vehicle id\")",
      kExitDuplicateId));
  std::string id;
  double lat = 0, lon = 0, alt = 100, yaw = 0, velocity = 20;
  std::optional<double> turn_radius;
  std::optional<std::string> config;
  bool quiet = false;
  dds::VehicleNodeOptions o;
  app.add_option("--id", id, "The vehicle's agent id")->required();
  app.add_option("--lat", lat, "Start latitude, degrees")
      ->required()
      ->check(number_in(ir::kLatitudeRange.low, ir::kLatitudeRange.high));
  app.add_option("--lon", lon, "Start longitude, degrees")
      ->required()
      ->check(number_in(ir::kLongitudeRange.low, ir::kLongitudeRange.high));
  app.add_option("--alt", alt, "Altitude, metres")
      ->default_val(100)
      ->check(number_in(ir::kAltitudeRange.low, ir::kAltitudeRange.high));
  app.add_option("--yaw", yaw, "Start heading, degrees clockwise from north")
      ->default_val(0)
      ->check(number_in(ir::kAngleRange.low, ir::kAngleRange.high));
  app.add_option("--velocity", velocity, "Speed, m/s")
      ->default_val(20)
      ->check(number_in(sim_runner::kFleetSpeedRange.low, sim_runner::kFleetSpeedRange.high));
  app.add_option("--turn-radius", turn_radius,
                 "Minimum turn radius, metres (default: from the speed, 100 m at 20 m/s)")
      ->check(number_in(sim_runner::kTurnRadiusRange.low, sim_runner::kTurnRadiusRange.high));
  app.add_option("--domain", o.domain, "DDS domain id (as the engine's)")
      ->default_val(0)
      ->check(CLI::Range(0, dds::kMaxDomainId));
  app.add_option("--speed", o.speed, "Simulated seconds per wall second (as the engine's)")
      ->default_val(1)
      ->check(number_in(0.01, 1000));
  app.add_option("--drop", o.drop,
                 "Test knob: drop each received sample with this probability")
      ->default_val(0)
      ->check(number_in(0, 0.95));
  app.add_option("--deaf-to", o.deaf_to,
                 "Test knob: drop every protocol message from this vehicle id (repeatable): "
                 "a one-way link, as it still hears this one");
  app.add_option("--lease", o.lease_seconds,
                 "Wall seconds of the heartbeat's lease (as the engine's --lease)")
      ->default_val(dds::kDefaultLeaseSeconds)
      ->check(number_in(0.05, 3600));
  app.add_option("--round", o.round_seconds,
                 fmt::format("Simulated seconds per protocol round (wall: / --speed, at least "
                             "{:g} s)",
                             dds::kMinRoundWallSeconds))
      ->default_val(0.25)
      ->check(number_in(0.01, 60));
  app.add_option("--seed", o.seed, "Seed of --drop")->default_val(1);
  app.add_option("--duplicate-confirm", o.duplicate_confirm_seconds,
                 "Wall seconds over which another process with this id, started earlier, "
                 "must be heard before this one stops (exit 3)")
      ->default_val(dds::kDefaultDuplicateConfirmSeconds)
      ->check(number_in(0.01, 60));
  std::string allocator = "improved";
  app.add_option("--allocator", allocator,
                 "The distributed protocol: improved (plan consensus, the default) or greedy "
                 "(the paper's consensus on the greedy's steps), docs/CCS.md and docs/DDS.md")
      ->check(CLI::IsMember({"greedy", "improved"}))
      ->default_val("improved");
  app.add_option("--dds-config", config,
                 "CycloneDDS XML configuration (default: CYCLONEDDS_URI if set, else the "
                 "one-machine configuration)")
      ->check(CLI::ExistingFile);
  app.add_flag("--quiet,-q", quiet, "No status lines");
  bool with_parent = false;
  app.add_flag("--exit-with-parent", with_parent,
               "Stop (SIGTERM) when the process that started this one ends (cslfleet passes it)");
  if (auto code = parse_command_line(app, argc, argv, out, err)) return *code;
  if (o.deaf_to.contains(id)) {
    err << "cslvehicle: --deaf-to names the vehicle itself (" << id << ")\n";
    return kExitUsage;
  }
  if (with_parent && !exit_with_parent()) {
    err << "cslvehicle: the process that started it has ended\n";
    return kExitErrors;
  }

  std::string error;
  auto xml = dds::choose_config(config, error);
  if (!xml) {
    err << "cslvehicle: " << error << '\n';
    return kExitErrors;
  }
  o.config_xml = std::move(*xml);
  o.allocator = allocator == "greedy" ? ccs::AllocatorKind::Greedy : ccs::AllocatorKind::Improved;
  o.vehicle = sim_runner::make_vehicle(id, {lat, lon, alt}, yaw, velocity, turn_radius);
  if (!quiet) o.log = &out;
  const int domain = o.domain;
  auto node = dds::VehicleNode::open(std::move(o), error);
  if (!node) {
    err << "cslvehicle: " << error << '\n';
    return kExitErrors;
  }
  if (!quiet) out << fmt::format("{}: up in domain {}\n", id, domain) << std::flush;
  node->run(stop);
  if (const auto& other = node->yielded_to()) {
    const double before = static_cast<double>(node->incarnation().start_ns - other->start_ns) / 1e9;
    err << fmt::format(
               "cslvehicle: another vehicle process uses the id '{}' on domain {} (started {:.1f} "
               "s before this one); this one stops\n",
               id, domain, before)
        << std::flush;
    return kExitDuplicateId;
  }
  if (!quiet) out << fmt::format("{}: stopped\n", id) << std::flush;
  return kExitOk;
}

}  // namespace csl::driver
