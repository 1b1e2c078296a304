#include "sim/fleet/vehicle.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace csl::sim {
namespace {
constexpr double kGravity = 9.80665;
}  // namespace

Vehicle::Vehicle(std::string id, const Pose& pose, VehicleParams params, double time,
                 ExecutorOptions options)
    : id_(std::move(id)), pose_(pose), params_(params), options_(options), time_(time),
      status_time_(time), next_track_sample_(time) {
  pose_.heading = normalize_angle(pose_.heading);
}

void Vehicle::assign_plan(std::vector<PlannedTask> plan) {
  const bool keep = executor_ && !plan.empty() && plan.front().id == plan_.front().id;
  if (!keep && executor_) {
    executor_.reset();
    status_time_ = time_;
  }
  plan_ = std::move(plan);
}

std::optional<std::string> Vehicle::current_task() const {
  if (!executor_) return std::nullopt;
  return plan_.front().id;
}

std::vector<std::string> Vehicle::plan_ids() const {
  std::vector<std::string> ids;
  ids.reserve(plan_.size());
  for (const PlannedTask& t : plan_) ids.push_back(t.id);
  return ids;
}

bool Vehicle::replace_geometry(std::string_view task_id, TaskGeometry geometry) {
  for (std::size_t i = 0; i < plan_.size(); ++i) {
    if (plan_[i].id != task_id) continue;
    plan_[i].geometry = geometry;
    if (i == 0 && executor_) executor_->replace_geometry(std::move(geometry), pose_);
    return true;
  }
  return false;
}

void Vehicle::start_next(std::vector<VehicleEvent>& events) {
  if (executor_ || plan_.empty()) return;
  executor_.emplace(plan_.front().geometry, pose_, params_, options_);
  status_time_ = time_;
  events.push_back({VehicleEventKind::TaskStarted, id_, plan_.front().id, time_});
}

void Vehicle::step(double dt, std::vector<VehicleEvent>& events) {
  if (!(dt > 0)) return;
  const auto steps = static_cast<long>(std::ceil(dt / kIntegrationStep - 1e-9));
  const double h = dt / static_cast<double>(std::max(1L, steps));
  for (long i = 0; i < std::max(1L, steps); ++i) integrate(h, events);
}

void Vehicle::integrate(double dt, std::vector<VehicleEvent>& events) {
  start_next(events);
  // A travel task may be done at once (e.g. already at the point): finish and go on,
  // at most a few per step so a plan of empty tasks cannot stall the step.
  for (int i = 0; i < 8 && executor_; ++i) {
    turn_rate_ = clamp_turn_rate(executor_->update(pose_), params_);
    if (!executor_->done()) break;
    events.push_back({VehicleEventKind::TaskDone, id_, plan_.front().id, time_});
    plan_.erase(plan_.begin());
    executor_.reset();
    status_time_ = time_;
    start_next(events);
  }
  if (!executor_) turn_rate_ = params_.max_turn_rate();  // idle: hold a circle
  pose_ = integrate_pose(pose_, params_.speed, turn_rate_, dt);
  time_ += dt;
  battery_ = std::max(0.0, battery_ - params_.battery_drain_per_second * dt);
  if (params_.track_sample_period > 0 && time_ >= next_track_sample_ - 1e-9) {
    track_.push_back({time_, pose_.position});
    next_track_sample_ = time_ + params_.track_sample_period;
  }
}

ir::ResourceRecord Vehicle::resource_record(const LocalFrame& frame) const {
  ir::ResourceRecord r;
  r.agent_id = id_;
  r.task_id = current_task();
  r.status = executor_ ? ir::ResourceStatus::Assigned : ir::ResourceStatus::Idle;
  r.status_time = status_time_;
  const GeoPosition geo = frame.to_geo(pose_.position, frame.origin().alt + params_.altitude);
  r.lat = geo.lat;
  r.lon = geo.lon;
  r.alt = geo.alt;
  r.yaw = yaw_degrees_from_heading(pose_.heading);
  r.pitch = 0.0;
  // Coordinated turn: bank angle atan(v * omega / g); right wing down (a clockwise,
  // negative turn rate) is positive roll.
  r.roll = -std::atan(params_.speed * turn_rate_ / kGravity) * 180 / std::numbers::pi;
  r.velocity = params_.speed;
  r.battery_level = battery_;
  if (battery_ <= 0) r.error_message = "battery empty";
  return r;
}

}  // namespace csl::sim
