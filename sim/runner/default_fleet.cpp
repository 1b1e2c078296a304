#include "sim/runner/default_fleet.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

#include "sim/geometry/local_frame.h"

namespace csl::sim_runner {
namespace {

struct Box {
  double min_lat = 90, max_lat = -90, min_lon = 180, max_lon = -180;
  bool empty = true;
  void add(const ast::Point& p) {
    min_lat = std::min(min_lat, p.lat);
    max_lat = std::max(max_lat, p.lat);
    min_lon = std::min(min_lon, p.lon);
    max_lon = std::max(max_lon, p.lon);
    empty = false;
  }
};

void add_points(const std::vector<ast::Element>& elements, Box& box) {
  for (const ast::Element& e : elements) {
    const auto* mission = std::get_if<ast::Mission>(&e.node);
    if (mission == nullptr) continue;
    if (mission->primitive) {
      for (const ast::Point& p : mission->primitive->points) box.add(p);
    }
    add_points(mission->children, box);
  }
}

}  // namespace

std::optional<sim::GeoPosition> centre_of_points(const ast::MclDocument& controller) {
  Box box;
  add_points(controller.elements, box);
  if (box.empty) return std::nullopt;
  return sim::GeoPosition{(box.min_lat + box.max_lat) / 2, (box.min_lon + box.max_lon) / 2, 0};
}

std::vector<VehicleSpec> default_fleet(const sim::GeoPosition& centre, int count,
                                       std::optional<double> turn_radius) {
  const sim::LocalFrame frame(centre.lat, centre.lon, 0);
  const double diagonal = kDefaultFleetDistance / std::numbers::sqrt2;
  std::vector<VehicleSpec> fleet;
  for (int i = 0; i < count; ++i) {
    // Side by side on the line through the start point, across the heading.
    const double offset = (i - (count - 1) / 2.0) * kDefaultFleetSpacing / std::numbers::sqrt2;
    const sim::Vec2 at(-diagonal - offset, -diagonal + offset);
    VehicleSpec v;
    v.id = "uav" + std::to_string(i + 1);
    v.params.altitude = 100 + 20.0 * (i % 5);  // a few levels, as in examples/fleets
    v.position = frame.to_geo(at, v.params.altitude);
    v.yaw_degrees = 45;  // towards the centre
    v.params.speed = kDefaultSpeed;
    v.params.turn_radius = turn_radius.value_or(turn_radius_for_speed(kDefaultSpeed));
    fleet.push_back(std::move(v));
  }
  return fleet;
}

}  // namespace csl::sim_runner
