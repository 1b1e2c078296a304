#include "sim/fleet/task_executor.h"

#include "sim/fleet/guidance.h"

namespace csl::sim {

TaskExecutor::TaskExecutor(TaskGeometry task, const Pose& from, const VehicleParams& params,
                           ExecutorOptions options)
    : task_(std::move(task)), params_(params), options_(options) {
  if (options_.lookahead <= 0) options_.lookahead = default_lookahead(params_);
  plan(from);
}

bool TaskExecutor::is_track() const {
  return task_.kind == ir::PrimitiveKind::LoiterPoint ||
         task_.kind == ir::PrimitiveKind::PatrolLine || task_.kind == ir::PrimitiveKind::PatrolArea;
}

void TaskExecutor::plan(const Pose& from) {
  path_ = plan_task_path(task_, from, params_.turn_radius);
  position_ = {};
  // A travel task without points (or already where it ends) is done at once.
  done_ = !is_track() && path_.at_end(position_);
}

void TaskExecutor::replace_geometry(TaskGeometry task, const Pose& from) {
  task_ = std::move(task);
  plan(from);
}

double TaskExecutor::update(const Pose& pose) {
  if (done_ || path_.empty()) return params_.max_turn_rate() / 2;
  // Look for the projection up to two steps of flight ahead of the last one.
  position_ = path_.project(position_, pose.position, 2 * params_.speed * kIntegrationStep + 1);
  if (!is_track()) {
    const bool reached = task_.kind == ir::PrimitiveKind::VisitPoint &&
                         (pose.position - task_.points.front()).norm() <= options_.acceptance_radius;
    if (reached || path_.at_end(position_)) {
      done_ = true;
      return params_.max_turn_rate() / 2;
    }
  }
  const Pose target = path_.pose_at(path_.advance(position_, options_.lookahead));
  return pursuit_turn_rate(pose, target.position, params_);
}

}  // namespace csl::sim
