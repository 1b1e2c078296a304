#include "sim/runner/fleet_port.h"

#include <algorithm>
#include <cmath>

#include "ir/state_vocabulary.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/problem.h"
#include "sim/geometry/primitive_geometry.h"

namespace csl::sim_runner {
FleetPort::FleetPort(sim::LocalFrame frame, std::unique_ptr<Allocator> allocator,
                     FleetPortOptions options)
    : fleet_(std::move(frame)),
      allocator_(std::move(allocator)),
      options_(std::move(options)) {
  std::stable_sort(options_.events.begin(), options_.events.end(),
                   [](const FleetEvent& a, const FleetEvent& b) { return a.time < b.time; });
  for (const VehicleSpec& v : options_.vehicles) join(v);
}

void FleetPort::join(const VehicleSpec& spec) {
  if (fleet_.join_at(spec.id, spec.position, spec.yaw_degrees, spec.params) == nullptr) return;
  logs_[spec.id] = VehicleLog{fleet_.time(), std::nullopt, 0, {}};
}

bool FleetPort::pending() const {
  return next_event_ < options_.events.size();
}

void FleetPort::publish(const ir::TaskState& changed) {
  now_ = changed.send_time;
  for (const ir::TaskRecord& r : changed.tasks) {
    const auto known = open_.find(r.id);
    if (ir::is_terminal(r.status) || !r.definition) {
      if (known != open_.end()) {
        open_.erase(known);
        tasks_changed_ = true;
      }
      continue;
    }
    sim::TaskGeometry geometry = sim::task_geometry(*r.definition, fleet_.frame());
    const bool updated =
        known != open_.end() && !sim::same_flight(*known->second.record.definition, *r.definition);
    if (updated) {
      // A mission update: the vehicle holding the task re-plans it, and keeps it.
      for (sim::Vehicle& v : fleet_.vehicles()) {
        if (v.replace_geometry(r.id, geometry)) started_.erase(v.id());
      }
    }
    open_[r.id] = OpenTask{r, std::move(geometry)};
    tasks_changed_ = true;
  }
}

void FleetPort::apply_fleet_events(double now) {
  constexpr double kSlack = 1e-9;
  while (next_event_ < options_.events.size() &&
         options_.events[next_event_].time <= now + kSlack) {
    const FleetEvent& e = options_.events[next_event_++];
    if (e.kind == FleetEvent::Kind::Join) {
      join(e.vehicle);
      continue;
    }
    for (sim::KmlTrack& t : sim::kml_tracks(fleet_)) {
      if (t.vehicle_id == e.vehicle.id) departed_tracks_.push_back(std::move(t));
    }
    if (fleet_.leave(e.vehicle.id)) {
      logs_[e.vehicle.id].left = now;
      started_.erase(e.vehicle.id);
    }
  }
}

void FleetPort::fly(double now) {
  const double dt = now - fleet_.time();
  if (dt <= 0) return;
  for (const sim::Vehicle& v : fleet_.vehicles()) logs_[v.id()].distance += v.params().speed * dt;
  for (const sim::VehicleEvent& e : fleet_.step(dt)) {
    vehicle_task_changed_ = true;
    if (e.kind != sim::VehicleEventKind::TaskDone) continue;
    allocator_->task_done(e.task_id, e.time);
    completions_.push_back(Completion{e.vehicle_id, e.task_id, e.time});
    logs_[e.vehicle_id].tasks_done.push_back(e.task_id);
    started_.erase(e.vehicle_id);
  }
}

// The heartbeat; for the task being flown, the estimate made when it started (cost by
// the same Dubins model the vehicle flies, from where it was), less the time since.
VehicleStatus FleetPort::status_of(const sim::Vehicle& v, double now) {
  VehicleStatus s{v.id(), v.pose(), v.params().speed, v.params().turn_radius, v.current_task(),
                  v.pose(), 0, false};
  if (!s.flying) return s;
  const auto task = open_.find(*s.flying);
  if (task == open_.end()) return s;
  auto it = started_.find(v.id());
  if (it == started_.end() || it->second.task != *s.flying) {
    const ccs::DubinsCostModel model;
    const ccs::Agent agent{v.id(), v.pose(), v.params().speed, v.params().turn_radius};
    const ccs::StepCost cost = model.append(agent, v.pose(), task->second.geometry);
    Started started{*s.flying, now, cost.cost / v.params().speed, cost.end,
                    ccs::never_ends(task->second.geometry.kind)};
    it = started_.insert_or_assign(v.id(), started).first;
  }
  s.flying_end = it->second.end;
  s.flying_seconds = std::max(0.0, it->second.seconds - (now - it->second.start));
  s.flying_closed = it->second.closed;
  return s;
}

void FleetPort::assign_plans() {
  for (sim::Vehicle& v : fleet_.vehicles()) {
    std::vector<sim::PlannedTask> plan;
    std::vector<std::string> ids;
    for (const std::string& id : allocator_->plan(v.id())) {
      const auto task = open_.find(id);
      if (task == open_.end()) continue;
      plan.push_back(sim::PlannedTask{id, task->second.geometry});
      ids.push_back(id);
    }
    if (ids != v.plan_ids()) v.assign_plan(std::move(plan));
  }
}

runtime::CcsReport FleetPort::collect() {
  const double now = now_;
  apply_fleet_events(now);
  fly(now);
  if (tasks_changed_) allocator_->set_tasks(open_);
  tasks_changed_ = false;
  for (const sim::Vehicle& v : fleet_.vehicles()) allocator_->heartbeat(now, status_of(v, now));
  allocator_->step(now);
  assign_plans();

  runtime::CcsReport report;
  report.task_updates = forwarded_.forward(allocator_->take_task_updates());
  if (now + 1e-9 >= next_resources_ || vehicle_task_changed_) {
    report.resources = fleet_.resource_state("fleet");
    report.resources->send_time = now;
    next_resources_ = now + options_.resource_period;
    vehicle_task_changed_ = false;
  }
  if (on_flown_) on_flown_(fleet_);
  return report;
}

std::vector<sim::KmlTrack> FleetPort::tracks() const {
  std::vector<sim::KmlTrack> all = departed_tracks_;
  for (sim::KmlTrack& t : sim::kml_tracks(fleet_)) all.push_back(std::move(t));
  return all;
}

}  // namespace csl::sim_runner
