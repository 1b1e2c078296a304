#pragma once
// The path a vehicle is to fly for its task: Dubins legs one after another (the
// approach from where the vehicle was, then the task's own legs), and for track tasks a
// loop: after the last leg the path goes on at leg `loop_from`, for ever.
#include <cstddef>
#include <optional>
#include <vector>

#include "sim/geometry/dubins.h"
#include "sim/geometry/task_geometry.h"

namespace csl::sim {

struct PathPosition {
  std::size_t leg = 0;
  double along = 0;  // metres into the leg
};

class PlannedPath {
 public:
  PlannedPath() = default;
  PlannedPath(std::vector<DubinsPath> legs, std::optional<std::size_t> loop_from);

  [[nodiscard]] bool empty() const { return legs_.empty(); }
  [[nodiscard]] bool cyclic() const { return loop_from_.has_value(); }
  [[nodiscard]] const std::vector<DubinsPath>& legs() const { return legs_; }
  // Length of one pass over all legs (the loop counted once).
  [[nodiscard]] double length() const;

  [[nodiscard]] Pose pose_at(const PathPosition& position) const;
  // `distance` metres further on (clamped at the end of a non-cyclic path).
  [[nodiscard]] PathPosition advance(PathPosition position, double distance) const;
  [[nodiscard]] bool at_end(const PathPosition& position) const;
  // The point of the path nearest `point` at or a little after `from` (Newton steps
  // along the tangent, at most `max_step` metres ahead): progress never goes back.
  [[nodiscard]] PathPosition project(const PathPosition& from, const Vec2& point,
                                     double max_step) const;

 private:
  std::vector<DubinsPath> legs_;
  std::optional<std::size_t> loop_from_;
  double loop_length_ = 0;  // of legs[loop_from..]
};

// The path for `task` from `from`, as route.h describes each primitive: the approach
// leg first. turn_radius: the vehicle's.
PlannedPath plan_task_path(const TaskGeometry& task, const Pose& from, double turn_radius);

}  // namespace csl::sim
