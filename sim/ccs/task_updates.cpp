#include "sim/ccs/task_updates.h"

#include <algorithm>
#include <cmath>

#include "ir/state_vocabulary.h"

namespace csl::ccs {

void TaskUpdates::report(const ir::TaskRecord& desired, const ir::TaskRecord* published,
                         double now) {
  const ir::TaskRecord* base = last(desired.id);
  if (base == nullptr) base = published;
  if (base != nullptr && ir::same_allocation(*base, desired)) return;
  ir::TaskRecord r = desired;
  if (base == nullptr || base->status != desired.status) r.status_time = now;
  reported_[r.id] = r;
  updates_.push_back(std::move(r));
}

void TaskUpdates::done(const std::string& task, const ir::TaskRecord* published, double now) {
  ir::TaskRecord r;
  if (const ir::TaskRecord* reported = last(task)) {
    r = *reported;
  } else if (published != nullptr) {
    r = *published;
  }
  r.id = task;
  r.status = ir::TaskStatus::Done;
  report(r, published, now);
}

const ir::TaskRecord* TaskUpdates::last(const std::string& task) const {
  const auto it = reported_.find(task);
  return it == reported_.end() ? nullptr : &it->second;
}

std::vector<ir::TaskRecord> TaskUpdates::take() {
  std::vector<ir::TaskRecord> out;
  out.swap(updates_);
  return out;
}

std::vector<ir::TaskRecord> ForwardedUpdates::forward(std::vector<ir::TaskRecord> updates) {
  std::vector<ir::TaskRecord> out;
  for (ir::TaskRecord& u : updates) {
    const auto last = forwarded_.find(u.id);
    if (last != forwarded_.end()) {
      const ir::TaskRecord& l = last->second;
      if (l.status == u.status && l.agent_id == u.agent_id && l.step == u.step &&
          std::abs(l.cost - u.cost) <= std::max(50.0, 0.1 * l.cost)) {
        continue;
      }
      if (l.status == ir::TaskStatus::Assigned && u.status == ir::TaskStatus::Assigned &&
          l.agent_id != u.agent_id) {
        ir::TaskRecord back = u;
        ir::set_todo(back);
        out.push_back(std::move(back));
      }
    }
    forwarded_[u.id] = u;
    out.push_back(std::move(u));
  }
  return out;
}

}  // namespace csl::ccs
