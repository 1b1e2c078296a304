#include "runtime/engine/test_ccs.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "ir/state_vocabulary.h"

namespace csl::runtime {

TestCcs::TestCcs(TestCcsScript script, double period)
    : script_(std::move(script)), period_(period) {}

void TestCcs::publish(const ir::TaskState& changed) {
  now_ = changed.send_time;
  published_ = true;
  for (const ir::TaskRecord& record : changed.tasks) view_[record.id] = record;
}

std::vector<const ir::TaskRecord*> TestCcs::tasks_in_order() const {
  std::vector<const ir::TaskRecord*> tasks;
  tasks.reserve(view_.size());
  for (const auto& [id, record] : view_) tasks.push_back(&record);
  std::stable_sort(tasks.begin(), tasks.end(), [](const auto* a, const auto* b) {
    return a->creation_time < b->creation_time;
  });
  return tasks;
}

void TestCcs::apply_update(const ir::TaskRecord& record, std::vector<ir::TaskRecord>& updates) {
  updates.push_back(record);
  auto it = view_.find(record.id);
  if (it != view_.end()) {
    it->second.status = record.status;
    it->second.status_time = record.status_time;
    it->second.agent_id = record.agent_id;
    it->second.step = record.step;
    it->second.cost = record.cost;
  }
}

CcsReport TestCcs::collect() {
  CcsReport report;
  if (!published_) return report;
  const auto cycle = static_cast<std::int64_t>(std::llround(now_ / period_));
  const double low = static_cast<double>(cycle - 1) * period_;
  const double high = static_cast<double>(cycle) * period_;

  for (const ScriptEvent& event : script_.events) {
    if (!(event.time > low && event.time <= high)) continue;
    ir::TaskRecord record;
    auto known = view_.find(event.task);
    if (known != view_.end()) record = known->second;
    record.id = event.task;
    record.status = event.status;
    record.status_time = now_;
    record.definition.reset();
    if (event.status == ir::TaskStatus::Assigned) {
      ir::set_assigned(record, event.agent, event.step, event.cost);
    } else if (event.status == ir::TaskStatus::Todo) {
      ir::set_todo(record);
    }
    apply_update(record, report.task_updates);
  }

  for (const ir::TaskRecord* task : tasks_in_order()) {
    ir::TaskRecord record = *task;
    record.definition.reset();
    const double age = now_ - task->status_time;
    if (script_.rule_agent && task->status == ir::TaskStatus::Todo &&
        age >= script_.rule_assign_after) {
      ir::set_assigned(record, *script_.rule_agent, 0, record.cost);
      record.status_time = now_;
      apply_update(record, report.task_updates);
    } else if (script_.rule_done_after && task->status == ir::TaskStatus::Assigned &&
               age >= *script_.rule_done_after &&
               !(task->definition && task->definition->behavior == ir::Behavior::Track)) {
      record.status = ir::TaskStatus::Done;
      record.status_time = now_;
      apply_update(record, report.task_updates);
    }
  }

  if (!report.task_updates.empty() || !reported_resources_) {
    report.resources = resources();
    reported_resources_ = true;
  }
  return report;
}

ir::ResourceState TestCcs::resources() const {
  std::set<std::string> agents;
  if (script_.rule_agent) agents.insert(*script_.rule_agent);
  for (const ScriptEvent& event : script_.events) {
    if (!event.agent.empty()) agents.insert(event.agent);
  }
  ir::ResourceState state;
  state.agent_id = "test-ccs";
  state.send_time = now_;
  const auto tasks = tasks_in_order();
  for (const std::string& agent : agents) {
    ir::ResourceRecord resource;
    resource.agent_id = agent;
    resource.status_time = now_;
    for (const ir::TaskRecord* task : tasks) {
      if (task->status == ir::TaskStatus::Assigned && task->agent_id == agent) {
        resource.status = ir::ResourceStatus::Assigned;
        resource.task_id = task->id;
        if (task->definition && !task->definition->points.empty()) {
          resource.lat = task->definition->points.front().lat;
          resource.lon = task->definition->points.front().lon;
        }
        break;
      }
    }
    state.resources.push_back(std::move(resource));
  }
  return state;
}

}  // namespace csl::runtime
