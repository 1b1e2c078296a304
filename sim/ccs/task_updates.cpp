#include "sim/ccs/task_updates.h"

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

}  // namespace csl::ccs
