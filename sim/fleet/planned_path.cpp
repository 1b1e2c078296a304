#include "sim/fleet/planned_path.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/geometry/route.h"

namespace csl::sim {

PlannedPath::PlannedPath(std::vector<DubinsPath> legs, std::optional<std::size_t> loop_from)
    : legs_(std::move(legs)), loop_from_(loop_from) {
  if (loop_from_ && *loop_from_ >= legs_.size()) loop_from_.reset();
  if (loop_from_) {
    for (std::size_t i = *loop_from_; i < legs_.size(); ++i) loop_length_ += legs_[i].length();
    if (!(loop_length_ > 0)) loop_from_.reset();  // an empty loop: hold at the end
  }
}

double PlannedPath::length() const {
  double total = 0;
  for (const DubinsPath& leg : legs_) total += leg.length();
  return total;
}

Pose PlannedPath::pose_at(const PathPosition& position) const {
  if (legs_.empty()) return {};
  return legs_[std::min(position.leg, legs_.size() - 1)].sample(position.along);
}

PathPosition PlannedPath::advance(PathPosition position, double distance) const {
  if (legs_.empty()) return position;
  position.along += distance;
  // Bounded: a loop of only empty legs must not spin for ever.
  for (std::size_t guard = 0; guard < 4 * legs_.size() + 4; ++guard) {
    const double length = legs_[position.leg].length();
    if (position.along <= length) return position;
    if (position.leg + 1 < legs_.size()) {
      position.along -= length;
      ++position.leg;
    } else if (loop_from_) {
      position.along = std::fmod(position.along - length, loop_length_);
      position.leg = *loop_from_;
    } else {
      position.along = length;
      return position;
    }
  }
  position.along = std::min(position.along, legs_[position.leg].length());
  return position;
}

bool PlannedPath::at_end(const PathPosition& position) const {
  if (legs_.empty()) return true;
  if (loop_from_) return false;
  return position.leg + 1 >= legs_.size() && position.along >= legs_.back().length() - 1e-6;
}

PathPosition PlannedPath::project(const PathPosition& from, const Vec2& point,
                                  double max_step) const {
  PathPosition best = from;
  double moved = 0;
  for (int i = 0; i < 3; ++i) {
    const Pose here = pose_at(best);
    const Vec2 tangent(std::cos(here.heading), std::sin(here.heading));
    const double step = std::clamp((point - here.position).dot(tangent), -moved, max_step - moved);
    if (std::abs(step) < 1e-6) break;
    if (step < 0) {
      // Back off within the current leg only (never behind `from`).
      best.along = std::max(best.along + step, best.leg == from.leg ? from.along : 0.0);
    } else {
      best = advance(best, step);
    }
    moved += step;
  }
  return best;
}

PlannedPath plan_task_path(const TaskGeometry& task, const Pose& from, double turn_radius) {
  std::vector<DubinsPath> legs;
  if (task.points.empty()) return {};
  switch (task.kind) {
    case ir::PrimitiveKind::VisitPoint:
      legs.push_back(dubins_to_point(from, task.points.front(), turn_radius).path);
      return PlannedPath(std::move(legs), std::nullopt);
    case ir::PrimitiveKind::LoiterPoint: {
      const LoiterEntry entry =
          loiter_entry(task.points.front(), loiter_radius(task, turn_radius), from, turn_radius);
      legs.push_back(entry.approach);
      DubinsPath circle;
      circle.start = entry.approach.sample(entry.approach.length());
      circle.radius = entry.radius;
      circle.word = entry.counter_clockwise ? DubinsWord::LSL : DubinsWord::RSR;
      circle.lengths = {2 * std::numbers::pi * entry.radius, 0, 0};
      legs.push_back(circle);
      return PlannedPath(std::move(legs), 1);
    }
    case ir::PrimitiveKind::VisitLine:
    case ir::PrimitiveKind::SweepArea:
    case ir::PrimitiveKind::PatrolLine:
    case ir::PrimitiveKind::PatrolArea: {
      const Route route = task_route(task, from, turn_radius);
      const auto& w = route.waypoints;
      legs.push_back(dubins_shortest(from, w.front(), turn_radius));
      for (std::size_t i = 1; i < w.size(); ++i) legs.push_back(dubins_shortest(w[i - 1], w[i], turn_radius));
      if (!route.cyclic) return PlannedPath(std::move(legs), std::nullopt);
      // Close the loop: last waypoint -> waypoints[cycle_start], then on from the leg
      // that leaves waypoints[cycle_start] (leg index cycle_start + 1).
      legs.push_back(dubins_shortest(w.back(), w[route.cycle_start], turn_radius));
      const std::size_t loop_from = route.cycle_start + 1 < w.size() ? route.cycle_start + 1 : legs.size() - 1;
      return PlannedPath(std::move(legs), loop_from);
    }
  }
  return {};
}

}  // namespace csl::sim
