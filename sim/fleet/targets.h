#pragma once
// Targets a simulated vehicle can see (docs/SIMULATOR.md, "Targets"): each has a name and
// a position; the first time any vehicle comes within the sensor radius of a target (in
// the fleet's local frame, horizontally), the target is seen, once per run, and raises
// the signal of its name at the target's position (docs/SEMANTICS.md section 10).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/fleet/fleet.h"

namespace csl::sim {

// The default sensor radius, metres: a small UAV's camera at ~100 m altitude picks out a
// vehicle on the ground within about this distance.
inline constexpr double kDefaultSensorRadius = 150.0;

struct Target {
  std::string name;
  GeoPosition position;
};

struct Sighting {
  std::string target;
  GeoPosition position;  // the target's
  std::string vehicle;   // who saw it
  double time = 0;
};

// "NAME:LAT:LON" (the --target option); nullopt with `error`. NAME is a signal name.
std::optional<Target> parse_target(std::string_view text, std::string& error);

class TargetSensor {
 public:
  TargetSensor(std::vector<Target> targets, double radius)
      : targets_(std::move(targets)), seen_(targets_.size(), false), radius_(radius) {}

  // The targets seen for the first time by the fleet's vehicles where they are now.
  std::vector<Sighting> look(const Fleet& fleet);
  [[nodiscard]] const std::vector<Target>& targets() const { return targets_; }

 private:
  std::vector<Target> targets_;
  std::vector<bool> seen_;
  double radius_;
};

}  // namespace csl::sim
