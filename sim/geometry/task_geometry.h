#pragma once
// What executing one CSL task costs a vehicle, shared by the allocator (costs of plans)
// and the fleet (what a vehicle actually flies), so the two agree.
//
// A task's geometry is its mission's primitive in the local frame. cost_from(pose) is
// the Dubins length from `pose` to the task's start plus the length of the task itself
// (travel tasks; a track task's own length counts as 0: it never ends by itself), and
// the pose the vehicle has when the task ends.
#include <optional>
#include <vector>

#include "ir/primitive_check.h"
#include "ir/vocabulary.h"
#include "sim/geometry/pose.h"

namespace csl::sim {

// Lane spacing of a sweep whose primitive gives no WIDTH, the checker's (ir/primitive_check.h).
// (The loiter radius defaults to the vehicle's turn radius: see loiter_radius in route.h.)
inline constexpr double kDefaultSweepWidth = ir::kDefaultSweepWidth;

struct TaskGeometry {
  ir::PrimitiveKind kind = ir::PrimitiveKind::VisitPoint;
  std::vector<Vec2> points;      // local frame; a polygon for areas (not closed)
  std::optional<double> radius;  // loiter radius
  std::optional<double> width;   // sweep lane spacing
};

struct TaskCost {
  double approach = 0;  // metres from the pose to where the task starts
  double execution = 0; // metres flown executing the task (0 for track tasks)
  Pose end;             // pose when the task is complete (for track tasks: where it starts)
  [[nodiscard]] double total() const { return approach + execution; }
};

// turn_radius: the vehicle's minimum turn radius. Without WIDTH a sweep uses
// kDefaultSweepWidth; without RADIUS a loiter circles at the turn radius. How each
// primitive is flown is described in route.h. A task without points costs nothing and
// ends at `from`.
TaskCost task_cost(const TaskGeometry& task, const Pose& from, double turn_radius);

}  // namespace csl::sim
