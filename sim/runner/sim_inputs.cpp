#include "sim/runner/sim_inputs.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <numbers>

#include "frontend/load.h"
#include "frontend/xml/state_xml.h"
#include "support/diagnostic_printer.h"
#include "support/file_reader.h"

namespace csl::sim_runner {
namespace {

constexpr double kGravity = 9.80665;
// The bank angle that gives the default vehicle its 100 m radius at 20 m/s.
const double kTanBank = kDefaultSpeed * kDefaultSpeed / (kGravity * 100.0);

std::optional<double> parse_double(std::string_view text) {
  double value = 0;
  const auto* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find(separator, start);
    parts.push_back(text.substr(start, at == std::string_view::npos ? at : at - start));
    if (at == std::string_view::npos) return parts;
    start = at + 1;
  }
}

std::optional<double> parse_time(std::string_view text, std::string_view option,
                                 std::string_view argument, std::string& error) {
  auto t = parse_double(text);
  if (!t || *t < 0) {
    error = fmt::format("{} {}: the time '{}' is not a number of seconds >= 0", option, argument,
                        text);
    return std::nullopt;
  }
  return t;
}

}  // namespace

VehicleSpec make_vehicle(std::string id, sim::GeoPosition where, double yaw, double speed,
                         std::optional<double> turn_radius) {
  VehicleSpec v;
  v.id = std::move(id);
  v.position = where;
  v.yaw_degrees = yaw;
  v.params.speed = speed;
  v.params.turn_radius = turn_radius.value_or(turn_radius_for_speed(speed));
  v.params.altitude = where.alt;  // above the frame origin, whose altitude is 0
  return v;
}

double turn_radius_for_speed(double speed) { return speed * speed / (kGravity * kTanBank); }

std::optional<std::vector<VehicleSpec>> read_fleet_file(const std::string& path,
                                                        std::optional<double> turn_radius,
                                                        std::string& error) {
  SourceManager sources;
  Diagnostics diags;
  std::optional<ir::ResourceState> state;
  if (auto id = frontend::read_source(sources, path, diags)) {
    state = frontend::read_resource_state_with(sources, *id, diags,
                                               frontend::ResourceStateRules{kFleetSpeedRange});
  }
  if (!state || diags.has_errors()) {
    error = diagnostics_text(sources, diags) +
            fmt::format("cslrun: --fleet {}: not a valid fleet file (a Resource_State document, "
                        "docs/SIMULATOR.md)", path);
    return std::nullopt;
  }
  std::vector<VehicleSpec> fleet;
  // The reader refused duplicate ids and numbers out of range, at their attributes.
  for (const ir::ResourceRecord& r : state->resources) {
    fleet.push_back(make_vehicle(r.agent_id, {r.lat, r.lon, r.alt}, r.yaw.value_or(0),
                                 r.velocity.value_or(kDefaultSpeed), turn_radius));
  }
  if (fleet.empty()) {
    error = fmt::format("cslrun: --fleet {}: the fleet has no vehicle (no RESOURCE)", path);
    return std::nullopt;
  }
  return fleet;
}

std::optional<TimedPatch> parse_timed_patch(std::string_view argument, std::string& error) {
  const std::size_t colon = argument.find(':');
  if (colon == std::string_view::npos || colon + 1 == argument.size()) {
    error = fmt::format("--patch {}: expected T:FILE (seconds of simulated time, a colon, an "
                        "RPL file), e.g. --patch 120:examples/fig8/2.xml", argument);
    return std::nullopt;
  }
  auto time = parse_time(argument.substr(0, colon), "--patch", argument, error);
  if (!time) return std::nullopt;
  TimedPatch patch{*time, std::string(argument.substr(colon + 1)), {}};
  // The one reader of user files: a folder, a device or a read error (/proc/self/mem) is
  // an error here, never an empty patch submitted later.
  FileContents contents = read_file(patch.path);
  if (contents.error) {
    error = fmt::format("--patch {}: {}", argument, *contents.error);
    return std::nullopt;
  }
  patch.text = std::move(contents.text);
  return patch;
}

std::optional<FleetEvent> parse_vehicle_leaves(std::string_view argument, std::string& error) {
  const auto parts = split(argument, ':');
  if (parts.size() != 2 || parts[1].empty()) {
    error = fmt::format("--vehicle-leaves {}: expected T:ID, e.g. --vehicle-leaves 60:uav2",
                        argument);
    return std::nullopt;
  }
  auto time = parse_time(parts[0], "--vehicle-leaves", argument, error);
  if (!time) return std::nullopt;
  FleetEvent e;
  e.kind = FleetEvent::Kind::Leave;
  e.time = *time;
  e.vehicle.id = std::string(parts[1]);
  return e;
}

std::optional<FleetEvent> parse_vehicle_joins(std::string_view argument,
                                              std::optional<double> turn_radius,
                                              std::string& error) {
  const auto parts = split(argument, ':');
  const auto usage = [&] {
    error = fmt::format("--vehicle-joins {}: expected T:ID:LAT:LON:YAW[:SPEED] (LAT, LON in "
                        "degrees, YAW degrees clockwise from north, SPEED m/s in [1, 1000]), e.g. "
                        "--vehicle-joins 60:uav3:35.70:-120.77:90", argument);
    return std::nullopt;
  };
  if (parts.size() != 5 && parts.size() != 6) return usage();
  if (parts[1].empty()) return usage();
  auto time = parse_time(parts[0], "--vehicle-joins", argument, error);
  if (!time) return std::nullopt;
  auto lat = parse_double(parts[2]);
  auto lon = parse_double(parts[3]);
  auto yaw = parse_double(parts[4]);
  auto speed = parts.size() == 6 ? parse_double(parts[5]) : std::optional<double>(kDefaultSpeed);
  if (!lat || !lon || !yaw || !speed || !ir::kLatitudeRange.contains(*lat) ||
      !ir::kLongitudeRange.contains(*lon) || !ir::kAngleRange.contains(*yaw) ||
      !kFleetSpeedRange.contains(*speed)) {
    return usage();
  }
  FleetEvent e;
  e.kind = FleetEvent::Kind::Join;
  e.time = *time;
  // Joiners fly at the default altitude above the frame origin.
  e.vehicle = make_vehicle(std::string(parts[1]), {*lat, *lon, sim::VehicleParams{}.altitude},
                           *yaw, *speed, turn_radius);
  return e;
}

}  // namespace csl::sim_runner
