#pragma once
// Private to runtime/core: the one place that mutates a CslState. Each mutation keeps
// the derived data (token counters, per-mission task lists, change log) consistent and,
// when an UndoLog is given, records how to take itself back. apply_patch rolls back a
// failed program with it; fire and apply_ccs_report run without one.
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ir/net_builder.h"
#include "runtime/core/csl_state.h"

namespace csl::runtime {

class UndoLog {
 public:
  void push(std::function<void()> step) { steps_.push_back(std::move(step)); }
  // Runs every step, newest first, and forgets them.
  void rollback();
  [[nodiscard]] std::size_t size() const { return steps_.size(); }

 private:
  std::vector<std::function<void()>> steps_;
};

class StateEditor {
 public:
  StateEditor(CslState& state, UndoLog* undo) : s_(state), undo_(undo) {}

  [[nodiscard]] const CslState& state() const { return s_; }
  [[nodiscard]] const ir::Net& net() const { return s_.net_; }

  // --- the Net ---
  std::optional<ir::AddedEntities> add_elements(MissionId scope,
                                                std::span<const ast::Element* const> elements,
                                                double since, Diagnostics& diagnostics);
  ir::Removed remove(ir::ElementRef element);
  void replace_primitive(MissionId mission, ast::Primitive primitive, std::optional<std::string> name);
  void replace_arc_rule(ir::InputArcId arc, ir::Net::ArcRule rule);
  void set_last_fired(TransitionId transition, double time);
  void set_round_robin(std::int32_t start);

  // --- tasks ---
  TaskId create_task(std::string id, MissionId mission, double now, bool token, Location location,
                     std::optional<GeoPoint> placed_at = std::nullopt);
  std::string fresh_task_id();
  void set_token(TaskId task, bool token);
  void set_status(TaskId task, ir::TaskStatus status, double time);
  void set_assignment(TaskId task, std::string agent, int step, double cost);
  void mark_changed(TaskId task);

  void set_resources(ir::ResourceState resources);
  void set_signal(const std::string& name, SignalValue value);

 private:
  TaskEntry& task(TaskId id) { return s_.tasks_[id.slot()]; }
  void link_token(const TaskEntry& t, TaskId id, bool on);
  void sync_mission_slots();
  void record(std::function<void()> step) {
    if (undo_ != nullptr) undo_->push(std::move(step));
  }

  CslState& s_;
  UndoLog* undo_;
};

}  // namespace csl::runtime
