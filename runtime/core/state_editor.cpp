#include "runtime/core/state_editor.h"

#include <utility>

namespace csl::runtime {

void UndoLog::rollback() {
  for (auto it = steps_.rbegin(); it != steps_.rend(); ++it) (*it)();
  steps_.clear();
}

void StateEditor::sync_mission_slots() {
  s_.mission_tokens_.resize(s_.net_.mission_count());
  s_.mission_tasks_.resize(s_.net_.mission_count());
}

std::optional<ir::AddedEntities> StateEditor::add_elements(
    MissionId scope, std::span<const ast::Element* const> elements, double since,
    Diagnostics& diagnostics) {
  auto added = ir::add_elements(s_.net_, scope, elements, since, diagnostics);
  if (!added) return added;
  sync_mission_slots();
  record([this, order = added->order] {
    for (auto it = order.rbegin(); it != order.rend(); ++it) s_.net_.unadd_last(*it);
    sync_mission_slots();
  });
  return added;
}

ir::Removed StateEditor::remove(ir::ElementRef element) {
  ir::Removed removed = s_.net_.remove(element);
  record([this, removed] { s_.net_.revive(removed); });
  return removed;
}

void StateEditor::replace_primitive(MissionId mission, ast::Primitive primitive,
                                    std::optional<std::string> name) {
  ast::Primitive old = s_.net_.replace_primitive(mission, std::move(primitive));
  std::optional<std::string> old_name = s_.net_.rename_mission(mission, std::move(name));
  record([this, mission, old = std::move(old), old_name = std::move(old_name)] {
    s_.net_.replace_primitive(mission, old);
    s_.net_.rename_mission(mission, old_name);
  });
}

void StateEditor::replace_arc_rule(ir::InputArcId arc, ir::Net::ArcRule rule) {
  ir::Net::ArcRule old = s_.net_.replace_arc_condition(arc, std::move(rule));
  record([this, arc, old = std::move(old)] { s_.net_.replace_arc_condition(arc, old); });
}

void StateEditor::set_last_fired(TransitionId transition, double time) {
  std::optional<double> old = s_.net_.transition(transition).last_fired;
  s_.net_.set_last_fired(transition, time);
  record([this, transition, old] { s_.net_.set_last_fired(transition, old); });
}

void StateEditor::set_round_robin(std::int32_t start) {
  std::int32_t old = s_.rr_start_;
  s_.rr_start_ = start;
  record([this, old] { s_.rr_start_ = old; });
}

void StateEditor::link_token(const TaskEntry& t, TaskId id, bool on) {
  MissionTokens& m = s_.mission_tokens_[t.mission.slot()];
  auto& set = m.by_status[static_cast<std::size_t>(t.status)];
  if (on) {
    set.insert(id.index);
    ++m.total;
    ++s_.token_count_;
  } else {
    set.erase(id.index);
    --m.total;
    --s_.token_count_;
  }
}

TaskId StateEditor::create_task(std::string id, MissionId mission, double now, bool token,
                                Location location, std::optional<GeoPoint> placed_at) {
  TaskId tid(static_cast<std::int32_t>(s_.tasks_.size()));
  TaskEntry entry;
  entry.id = std::move(id);
  entry.mission = mission;
  entry.mission_id = s_.net_.mission(mission).id;
  entry.creation_time = now;
  entry.status = ir::TaskStatus::Todo;
  entry.status_time = now;
  entry.location = location;
  entry.placed_at = placed_at;
  s_.task_ids_.emplace(entry.id, tid);
  s_.tasks_.push_back(std::move(entry));
  s_.mission_tasks_[mission.slot()].push_back(tid);
  record([this, mission] {
    s_.mission_tasks_[mission.slot()].pop_back();
    s_.task_ids_.erase(s_.tasks_.back().id);
    s_.tasks_.pop_back();
  });
  mark_changed(tid);
  if (token) set_token(tid, true);
  return tid;
}

std::string StateEditor::fresh_task_id() {
  std::uint64_t old = s_.next_fresh_;
  std::uint64_t n = old;
  std::string id = std::to_string(n);
  while (s_.task_ids_.find(id) != s_.task_ids_.end()) id = std::to_string(++n);
  s_.next_fresh_ = n + 1;
  record([this, old] { s_.next_fresh_ = old; });
  return id;
}

void StateEditor::set_token(TaskId id, bool token) {
  TaskEntry& t = task(id);
  if (t.token == token) return;
  t.token = token;
  link_token(t, id, token);
  record([this, id, token] {
    TaskEntry& e = task(id);
    e.token = !token;
    link_token(e, id, !token);
  });
}

void StateEditor::set_status(TaskId id, ir::TaskStatus status, double time) {
  TaskEntry& t = task(id);
  ir::TaskStatus old = t.status;
  double old_time = t.status_time;
  if (t.token) link_token(t, id, false);
  t.status = status;
  t.status_time = time;
  if (t.token) link_token(t, id, true);
  record([this, id, old, old_time] {
    TaskEntry& e = task(id);
    if (e.token) link_token(e, id, false);
    e.status = old;
    e.status_time = old_time;
    if (e.token) link_token(e, id, true);
  });
}

void StateEditor::set_assignment(TaskId id, std::string agent, int step, double cost) {
  TaskEntry& t = task(id);
  std::string old_agent = std::move(t.agent);
  int old_step = t.step;
  double old_cost = t.cost;
  t.agent = std::move(agent);
  t.step = step;
  t.cost = cost;
  record([this, id, old_agent = std::move(old_agent), old_step, old_cost] {
    TaskEntry& e = task(id);
    e.agent = old_agent;
    e.step = old_step;
    e.cost = old_cost;
  });
}

void StateEditor::mark_changed(TaskId id) {
  TaskEntry& t = task(id);
  std::size_t old = t.last_change;
  s_.change_log_.push_back(id);
  t.last_change = s_.change_log_.size();
  record([this, id, old] {
    s_.change_log_.pop_back();
    task(id).last_change = old;
  });
}

void StateEditor::set_resources(ir::ResourceState resources) {
  ir::ResourceState old = std::move(s_.resources_);
  s_.resources_ = std::move(resources);
  if (undo_ != nullptr) record([this, old = std::move(old)] { s_.resources_ = old; });
}

void StateEditor::set_signal(const std::string& name, SignalValue value) {
  auto it = s_.signals_.find(name);
  if (it == s_.signals_.end()) {
    s_.signals_.emplace(name, std::move(value));
    record([this, name] { s_.signals_.erase(name); });
    return;
  }
  SignalValue old = std::exchange(it->second, std::move(value));
  record([this, name, old = std::move(old)] { s_.signals_[name] = old; });
}

}  // namespace csl::runtime
