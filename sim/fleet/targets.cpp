#include "sim/fleet/targets.h"

#include <fmt/format.h>

#include <cmath>

#include "ir/signal_names.h"
#include "support/numbers.h"

namespace csl::sim {

std::optional<Target> parse_target(std::string_view text, std::string& error) {
  const auto first = text.find(':');
  const auto second = first == std::string_view::npos ? first : text.find(':', first + 1);
  if (second == std::string_view::npos || text.find(':', second + 1) != std::string_view::npos) {
    error = fmt::format("--target {}: expected NAME:LAT:LON", text);
    return std::nullopt;
  }
  Target t;
  t.name = std::string(text.substr(0, first));
  auto lat = parse_number(text.substr(first + 1, second - first - 1));
  auto lon = parse_number(text.substr(second + 1));
  if (!ir::is_signal_name(t.name)) {
    error = fmt::format("--target {}: '{}' is not a signal name (a letter or '_', then letters, "
                        "digits and '_')",
                        text, t.name);
    return std::nullopt;
  }
  if (!lat || !std::isfinite(*lat) || *lat < -90 || *lat > 90 || !lon || !std::isfinite(*lon) ||
      *lon < -180 || *lon > 180) {
    error = fmt::format("--target {}: LAT must be a number in [-90, 90] and LON in [-180, 180]",
                        text);
    return std::nullopt;
  }
  t.position = GeoPosition{*lat, *lon, 0};
  return t;
}

std::vector<Sighting> TargetSensor::look(const Fleet& fleet) {
  std::vector<Sighting> out;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    if (seen_[i]) continue;
    const Vec2 at = fleet.frame().to_local(targets_[i].position.lat, targets_[i].position.lon);
    for (const Vehicle& v : fleet.vehicles()) {
      if ((v.pose().position - at).norm() <= radius_) {
        seen_[i] = true;
        out.push_back(Sighting{targets_[i].name, targets_[i].position, v.id(), fleet.time()});
        break;
      }
    }
  }
  return out;
}

}  // namespace csl::sim
