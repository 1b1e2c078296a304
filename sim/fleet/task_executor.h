#pragma once
// Flies one task: plans the path for the task's primitive from the vehicle's pose
// (planned_path.h, route.h), then, step by step, tracks progress along it and gives the
// turn-rate command (guidance.h). It also decides when a travel task is done:
//   visit point   within the acceptance radius of the point, or at the path's end;
//   visit line    at the end of the last leg (the polyline flown to its end);
//   sweep area    at the end of the last lane (all lanes flown);
//   loiter point, patrol line, patrol area: never (track tasks end only by RPL).
#include "sim/fleet/kinematics.h"
#include "sim/fleet/planned_path.h"
#include "sim/geometry/task_geometry.h"

namespace csl::sim {

// A visit point is done within this distance of the point: the footprint a small UAV's
// camera sees the point from, and half a turn radius of the defaults.
inline constexpr double kDefaultAcceptanceRadius = 50.0;

struct ExecutorOptions {
  double acceptance_radius = kDefaultAcceptanceRadius;  // metres, visit point only
  double lookahead = 0;  // metres of path; 0: default_lookahead(params)
};

class TaskExecutor {
 public:
  TaskExecutor(TaskGeometry task, const Pose& from, const VehicleParams& params,
               ExecutorOptions options = {});

  // One guidance update at the vehicle's pose: advances the progress along the path and
  // returns the turn-rate command (rad/s, clamped). Once done, holds a gentle turn.
  double update(const Pose& pose);

  [[nodiscard]] bool done() const { return done_; }
  [[nodiscard]] bool is_track() const;
  // A mission update (RPL UPDATE of the task's mission): the new geometry replaces the
  // old and the path is re-planned from `from`, without reassignment.
  void replace_geometry(TaskGeometry task, const Pose& from);

  [[nodiscard]] const TaskGeometry& geometry() const { return task_; }
  [[nodiscard]] const PlannedPath& path() const { return path_; }
  [[nodiscard]] PathPosition position() const { return position_; }

 private:
  void plan(const Pose& from);

  TaskGeometry task_;
  VehicleParams params_;
  ExecutorOptions options_;
  PlannedPath path_;
  PathPosition position_;
  bool done_ = false;
};

}  // namespace csl::sim
