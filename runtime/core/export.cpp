#include "runtime/core/export.h"

#include <algorithm>

namespace csl::runtime {
namespace {

ir::TaskRecord record_of(const CslState& state, const TaskEntry& task) {
  ir::TaskRecord r;
  r.id = task.id;
  r.mission = task.mission_id;
  r.creation_time = task.creation_time;
  r.status = task.status;
  r.status_time = task.status_time;
  r.agent_id = task.agent;
  r.step = task.step;
  r.cost = task.cost;
  const ir::MissionNode& mission = state.net().mission(task.mission);
  if (!ir::is_terminal(task.status) && mission.alive) r.definition = mission.primitive;
  // An `at signal` task flies its own point (docs/SEMANTICS.md section 10).
  if (r.definition && r.definition->at_signal) {
    r.definition->at_signal.reset();
    r.definition->points.clear();
    if (task.placed_at) {
      ast::Point point;
      point.lat = task.placed_at->lat;
      point.lon = task.placed_at->lon;
      r.definition->points.push_back(point);
    } else {
      r.definition.reset();  // not placed (its mission was updated to `at signal` later)
    }
  }
  return r;
}

ir::TaskState header(double now) {
  ir::TaskState out;
  out.agent_id = "publisher";
  out.send_time = now;
  return out;
}

}  // namespace

ir::TaskState task_state(const CslState& state, double now) {
  ir::TaskState out = header(now);
  out.tasks.reserve(state.task_count());
  for (std::size_t i = 0; i < state.task_count(); ++i) {
    out.tasks.push_back(record_of(state, state.task(TaskId(static_cast<std::int32_t>(i)))));
  }
  return out;
}

ir::TaskState task_state_since(const CslState& state, TaskChangeMark since, double now) {
  ir::TaskState out = header(now);
  const std::vector<TaskId>& log = state.change_log();
  std::vector<std::int32_t> changed;
  for (std::size_t pos = since.position; pos < log.size(); ++pos) {
    const TaskEntry& task = state.task(log[pos]);
    if (task.last_change == pos + 1) changed.push_back(log[pos].index);  // its latest entry only
  }
  std::sort(changed.begin(), changed.end());
  out.tasks.reserve(changed.size());
  for (std::int32_t index : changed) out.tasks.push_back(record_of(state, state.task(TaskId(index))));
  return out;
}

ir::TokenState token_state(const CslState& state) {
  ir::TokenState out;
  out.tokens.reserve(state.token_count());
  for (std::size_t i = 0; i < state.task_count(); ++i) {
    const TaskEntry& task = state.task(TaskId(static_cast<std::int32_t>(i)));
    if (task.token) out.tokens.push_back(ir::TokenRecord{task.mission_id, task.id});
  }
  return out;
}

ast::MclDocument controller_document(const CslState& state) {
  ast::MclDocument doc = ir::to_document(state.net(), state.task_count());
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < state.task_count(); ++i) {
      const TaskEntry& task = state.task(TaskId(static_cast<std::int32_t>(i)));
      if (!state.net().mission(task.mission).alive) continue;
      ast::Ref mission{task.mission_id, Location{}};
      ast::Ref id{task.id, Location{}};
      if (pass == 0 && task.token) {
        doc.elements.push_back(ast::Element{ast::Token{mission, id, Location{}}});
      } else if (pass == 1 && !task.token && !ir::is_terminal(task.status)) {
        doc.elements.push_back(ast::Element{ast::Task{mission, id, Location{}}});
      }
    }
  }
  return doc;
}

}  // namespace csl::runtime
