#include "dds/engine_port.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <ostream>

#include "dds/topics.h"
#include "ir/state_vocabulary.h"

namespace csl::dds {

std::unique_ptr<EnginePort> EnginePort::open(EnginePortOptions options, std::string& error) {
  auto participant = Participant::open(options.domain, options.config_xml, error);
  if (!participant) return nullptr;
  auto tasks = Writer<TaskStateMsg>::open(*participant, kTaskStateType, kTaskStateTopic,
                                          task_state_qos(), error);
  if (!tasks) return nullptr;
  auto reports = Reader<TaskReportMsg>::open(*participant, kTaskReportType, kTaskReportTopic,
                                             task_report_qos(options.lease_seconds), error);
  if (!reports) return nullptr;
  auto resources = Reader<ResourceStateMsg>::open(*participant, kResourceStateType,
                                                  kResourceStateTopic, resource_state_qos(), error);
  if (!resources) return nullptr;
  auto signals = SignalReader::open(*participant, options.log, error);
  if (!signals) return nullptr;
  return std::unique_ptr<EnginePort>(new EnginePort(std::move(options), std::move(*participant),
                                                    std::move(*tasks), std::move(*reports),
                                                    std::move(*resources), std::move(signals)));
}

EnginePort::EnginePort(EnginePortOptions options, Participant participant,
                       Writer<TaskStateMsg> tasks, Reader<TaskReportMsg> reports,
                       Reader<ResourceStateMsg> resources, std::unique_ptr<SignalReader> signals)
    : options_(std::move(options)),
      participant_(std::move(participant)),
      task_writer_(std::move(tasks)),
      report_reader_(std::move(reports)),
      resource_reader_(std::move(resources)),
      signals_(std::move(signals)),
      opened_(std::chrono::steady_clock::now()) {}

void EnginePort::publish(const ir::TaskState& changed) {
  now_ = changed.send_time;
  for (const ir::TaskRecord& r : changed.tasks) tasks_[r.id] = r;
  if (!changed.tasks.empty() || !written_) write_tasks();
}

void EnginePort::write_tasks() {
  ir::TaskState state{"publisher", now_, {}};
  state.tasks.reserve(tasks_.size());
  for (const auto& [id, r] : tasks_) state.tasks.push_back(r);
  OwnedSample<TaskStateMsg> sample(kTaskStateType);
  encode(state, *sample);
  task_writer_.write(sample.value());
  written_ = true;
  last_write_ = std::chrono::steady_clock::now();
}

// A vehicle this port has not heard of yet may be alive during the first two leases
// (discovery): a restarted engine must not take tasks from vehicles it has not met.
bool EnginePort::may_be_alive(const std::string& vehicle) const {
  const auto it = vehicles_.find(vehicle);
  if (it != vehicles_.end()) return it->second.alive;
  const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - opened_).count();
  return since < 2 * options_.lease_seconds;
}

void EnginePort::read_reports() {
  report_reader_.read([&](const TaskReportMsg& msg, const dds_sample_info_t& info) {
    const bool alive = info.instance_state == DDS_IST_ALIVE;
    std::string id;
    if (info.valid_data) {
      id = str(msg.vehicle_id);
    } else {
      // An instance that changed state without data: find it by its handle.
      TaskReportMsg key{};
      if (dds_instance_get_key(report_reader_.get(), info.instance_handle, &key) < 0) return;
      id = str(key.vehicle_id);
      dds_sample_free(&key, &kTaskReportType, DDS_FREE_CONTENTS);
    }
    Vehicle& v = vehicles_[id];
    if (info.valid_data) v.report = decode(msg);
    if (options_.log != nullptr && v.alive != alive) {
      *options_.log << fmt::format("cslrun: vehicle {} {}\n", id,
                                   alive ? "joined" : "lost (no heartbeat within the lease)");
    }
    if (v.alive && !alive) {
      losses_.push_back(VehicleLoss{id, now_, std::chrono::steady_clock::now()});
      resources_.erase(id);
    }
    v.alive = alive;
  });
}

void EnginePort::decide(double now) {
  std::map<std::string, std::string> done_by;
  for (const auto& [id, v] : vehicles_) {
    for (const std::string& t : v.report.done) done_by.emplace(t, id);
  }
  for (const auto& [id, published] : tasks_) {
    if (ir::is_terminal(published.status)) continue;
    if (const auto d = done_by.find(id); d != done_by.end()) {
      ir::TaskRecord r = published;
      if (const ir::TaskRecord* last = updates_.last(id)) r = *last;
      r.agent_id = d->second;
      r.status = ir::TaskStatus::Done;
      updates_.report(r, &published, now);
      continue;
    }
    // The live vehicle that plans it: the one flying it, then the latest epoch, then id.
    const Vehicle* best = nullptr;
    const PlanStep* best_step = nullptr;
    std::string best_id;
    for (const auto& [vid, v] : vehicles_) {
      if (!v.alive) continue;
      for (const PlanStep& s : v.report.plan) {
        if (s.task != id) continue;
        const bool better =
            best == nullptr ||
            (v.report.flying == id) > (best->report.flying == id) ||
            ((v.report.flying == id) == (best->report.flying == id) && v.report.epoch > best->report.epoch);
        if (better) {
          best = &v;
          best_step = &s;
          best_id = vid;
        }
      }
    }
    ir::TaskRecord r = published;
    if (best != nullptr) {
      ir::set_assigned(r, best_id, best_step->step, best_step->cost);
      updates_.report(r, &published, now);
      continue;
    }
    const ir::TaskRecord* last = updates_.last(id);
    if (last == nullptr) last = &published;
    if (last->status != ir::TaskStatus::Assigned) continue;
    const auto holder = vehicles_.find(last->agent_id);
    const bool gone = !may_be_alive(last->agent_id);
    const bool dropped = holder != vehicles_.end() && holder->second.alive &&
                         holder->second.report.settled;
    if (!gone && !dropped) continue;
    ir::set_todo(r);
    updates_.report(r, &published, now);
  }
}

runtime::CcsReport EnginePort::collect() {
  const double now = now_;
  const auto wall = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(wall - last_write_).count() >= options_.resend_seconds) {
    write_tasks();
  }
  read_reports();
  decide(now);
  warn_todo();
  runtime::CcsReport report;
  report.task_updates = forwarded_.forward(updates_.take());

  resource_reader_.take([&](const ResourceStateMsg& msg, const dds_sample_info_t& info) {
    if (!info.valid_data) return;
    for (ir::ResourceRecord& r : decode(msg).resources) {
      if (!may_be_alive(r.agent_id) || ir::resource_problem(r)) continue;
      resources_[r.agent_id] = std::move(r);
      resources_changed_ = true;
    }
  });
  if (resources_changed_ && now + 1e-9 >= next_resources_) {
    ir::ResourceState state{"fleet", now, {}};
    for (const auto& [id, r] : resources_) state.resources.push_back(r);
    report.resources = std::move(state);
    next_resources_ = now + options_.resource_period;
    resources_changed_ = false;
  }
  return report;
}

void EnginePort::warn_todo() {
  if (options_.log == nullptr || options_.todo_warning_seconds <= 0) return;
  const auto wall = std::chrono::steady_clock::now();
  const std::vector<std::string> live = live_vehicles();
  for (auto it = todo_.begin(); it != todo_.end();) {
    const auto task = tasks_.find(it->first);
    const bool still = !live.empty() && task != tasks_.end() &&
                       task->second.status == ir::TaskStatus::Todo;
    if (still) {
      ++it;
      continue;
    }
    if (it->second.logged && task != tasks_.end() &&
        task->second.status == ir::TaskStatus::Assigned) {
      *options_.log << fmt::format(
          "cslrun: task {} assigned to {} after {:.1f} s todo\n", it->first,
          task->second.agent_id, std::chrono::duration<double>(wall - it->second.since).count());
      options_.log->flush();
    }
    it = todo_.erase(it);
  }
  if (live.empty()) return;
  bool wrote = false;
  for (const auto& [id, r] : tasks_) {
    if (r.status != ir::TaskStatus::Todo) continue;
    Todo& t = todo_.try_emplace(id, Todo{wall}).first->second;
    const double seconds = std::chrono::duration<double>(wall - t.since).count();
    if (t.logged || seconds < options_.todo_warning_seconds) continue;
    t.logged = true;
    std::string epochs;
    for (const std::string& v : live) {
      epochs += fmt::format("{}{} {}", epochs.empty() ? "" : ", ", v, vehicles_.at(v).report.epoch);
    }
    *options_.log << fmt::format(
        "cslrun: task {} todo for {:.1f} s with {} vehicle{} alive (epochs: {})\n", id, seconds,
        live.size(), live.size() == 1 ? "" : "s", epochs);
    wrote = true;
  }
  if (wrote) options_.log->flush();
}

std::vector<std::string> EnginePort::live_vehicles() const {
  std::vector<std::string> ids;
  for (const auto& [id, v] : vehicles_) {
    if (v.alive) ids.push_back(id);
  }
  return ids;
}

}  // namespace csl::dds
