#include "sim/geometry/route.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/geometry/sweep_lanes.h"

namespace csl::sim {
namespace {

double heading_of(const Vec2& from, const Vec2& to) {
  const Vec2 d = to - from;
  return normalize_angle(std::atan2(d.y(), d.x()));
}

// Poses through a polyline: each vertex with the heading of the leg arriving there.
void append_polyline(const std::vector<Vec2>& points, std::vector<Pose>& out) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    double heading = 0;
    if (points.size() >= 2) {
      heading = i == 0 ? heading_of(points[0], points[1]) : heading_of(points[i - 1], points[i]);
    }
    out.push_back({points[i], heading});
  }
}

Route line_route(const std::vector<Vec2>& points) {
  Route route;
  append_polyline(points, route.waypoints);
  return route;
}

Route patrol_line_route(const std::vector<Vec2>& points) {
  Route route = line_route(points);
  if (points.size() < 2) return route;
  for (std::size_t i = points.size() - 1; i-- > 0;) {
    route.waypoints.push_back({points[i], heading_of(points[i + 1], points[i])});
  }
  route.cyclic = true;
  route.cycle_start = 1;
  return route;
}

Route patrol_area_route(const std::vector<Vec2>& polygon) {
  std::vector<Vec2> closed = polygon;
  if (!polygon.empty()) closed.push_back(polygon.front());
  Route route = line_route(closed);
  route.cyclic = polygon.size() >= 2;
  route.cycle_start = 1;
  return route;
}

// The lanes flown in order: pass k reversed when k is odd (boustrophedon), the whole
// order reversed by `last_first`, every direction flipped by `flip`.
Route sweep_route(const std::vector<std::vector<Lane>>& passes, bool last_first, bool flip) {
  Route route;
  for (std::size_t i = 0; i < passes.size(); ++i) {
    const std::size_t k = last_first ? passes.size() - 1 - i : i;
    const bool backwards = (i % 2 == 1) != flip;
    const std::vector<Lane>& pass = passes[k];
    for (std::size_t j = 0; j < pass.size(); ++j) {
      const Lane& lane = backwards ? pass[pass.size() - 1 - j] : pass[j];
      const Vec2 a = backwards ? lane.to : lane.from;
      const Vec2 b = backwards ? lane.from : lane.to;
      const double heading = heading_of(a, b);
      route.waypoints.push_back({a, heading});
      route.waypoints.push_back({b, heading});
    }
  }
  return route;
}

}  // namespace

double loiter_radius(const TaskGeometry& task, double turn_radius) {
  return std::max(task.radius.value_or(turn_radius), turn_radius);
}

double sweep_width(const TaskGeometry& task) {
  return task.width.value_or(kDefaultSweepWidth);
}

double polyline_length(const std::vector<Vec2>& points) {
  double length = 0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

double route_length(const Route& route, double turn_radius) {
  double total = 0;
  for (std::size_t i = 1; i < route.waypoints.size(); ++i) {
    total += dubins_length(route.waypoints[i - 1], route.waypoints[i], turn_radius);
  }
  return total;
}

Route task_route(const TaskGeometry& task, const Pose& from, double turn_radius) {
  switch (task.kind) {
    case ir::PrimitiveKind::VisitPoint:
    case ir::PrimitiveKind::VisitLine:
    case ir::PrimitiveKind::LoiterPoint:
      return line_route(task.points);
    case ir::PrimitiveKind::PatrolLine:
      return patrol_line_route(task.points);
    case ir::PrimitiveKind::PatrolArea:
      return patrol_area_route(task.points);
    case ir::PrimitiveKind::SweepArea: {
      std::vector<Route> routes = sweep_routes(task);
      if (routes.empty()) return line_route(task.points);
      std::size_t best = 0;
      double best_cost = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < routes.size(); ++i) {
        const double cost = dubins_length(from, routes[i].waypoints.front(), turn_radius) +
                            route_length(routes[i], turn_radius);
        if (cost < best_cost) {
          best_cost = cost;
          best = i;
        }
      }
      return std::move(routes[best]);
    }
  }
  return {};
}

std::vector<Route> sweep_routes(const TaskGeometry& task) {
  std::vector<Route> routes;
  const auto passes = sweep_passes(task.points, sweep_width(task));
  if (passes.empty()) return routes;
  for (const bool last_first : {false, true}) {
    for (const bool flip : {false, true}) routes.push_back(sweep_route(passes, last_first, flip));
  }
  return routes;
}

LoiterEntry loiter_entry(const Vec2& centre, double radius, const Pose& from,
                         double turn_radius) {
  constexpr int kSamples = 24;
  constexpr int kRefinements = 24;
  auto entry_pose = [&](double angle, bool ccw) {
    return Pose{centre + radius * Vec2(std::cos(angle), std::sin(angle)),
                normalize_angle(angle + (ccw ? 1 : -1) * std::numbers::pi / 2)};
  };
  auto cost = [&](double angle, bool ccw) {
    return dubins_length(from, entry_pose(angle, ccw), turn_radius);
  };
  double best_angle = 0, best_cost = std::numeric_limits<double>::infinity();
  bool best_ccw = true;
  for (const bool ccw : {true, false}) {
    for (int i = 0; i < kSamples; ++i) {
      const double angle = kTwoPi * i / kSamples;
      const double c = cost(angle, ccw);
      if (c < best_cost) {
        best_cost = c;
        best_angle = angle;
        best_ccw = ccw;
      }
    }
  }
  // Golden-section search in the neighbouring sample intervals.
  const double golden = (std::sqrt(5.0) - 1) / 2;
  double lo = best_angle - kTwoPi / kSamples, hi = best_angle + kTwoPi / kSamples;
  for (int i = 0; i < kRefinements; ++i) {
    const double a = hi - golden * (hi - lo), b = lo + golden * (hi - lo);
    if (cost(a, best_ccw) < cost(b, best_ccw)) hi = b; else lo = a;
  }
  const double mid = (lo + hi) / 2;
  if (cost(mid, best_ccw) < best_cost) best_angle = mid;
  LoiterEntry entry;
  entry.centre = centre;
  entry.radius = radius;
  entry.counter_clockwise = best_ccw;
  entry.approach = dubins_shortest(from, entry_pose(best_angle, best_ccw), turn_radius);
  return entry;
}

}  // namespace csl::sim
