// Conditions, actions and firing (docs/SEMANTICS.md section 4).
#include "runtime/core/firing.h"

#include <algorithm>

#include "runtime/core/state_editor.h"

namespace csl::runtime {
namespace {

// Times are sums of cycle periods; allow for rounding in `now - ref >= timer`.
constexpr double kTimeSlack = 1e-9;

std::size_t status_index(ir::TaskStatus s) { return static_cast<std::size_t>(s); }

// The token `remove(one)` takes: the oldest task with the arc's status (scope task),
// else the oldest tokened task. -1 when the mission holds no token.
std::int32_t token_to_remove(const MissionTokens& tokens, const ast::Condition& condition) {
  if (const auto* s = std::get_if<ast::StatusCondition>(&condition.test)) {
    if (s->scope == ir::Scope::Task) {
      const auto& set = tokens.by_status[status_index(s->status)];
      if (!set.empty()) return *set.begin();
    }
  }
  std::int32_t oldest = -1;
  for (const auto& set : tokens.by_status) {
    if (!set.empty() && (oldest < 0 || *set.begin() < oldest)) oldest = *set.begin();
  }
  return oldest;
}

void remove_token(StateEditor& editor, std::int32_t index, Firing& firing) {
  TaskId id(index);
  editor.set_token(id, false);
  const TaskEntry& task = editor.state().task(id);
  firing.removed.push_back(RemovedToken{id, task.id, task.mission_id});
}

Firing fire_one(StateEditor& editor, TransitionId tid, double now) {
  const ir::Net& net = editor.net();
  const ir::TransitionNode& transition = net.transition(tid);
  Firing firing{tid, transition.id, now, {}, {}, {}};
  for (ir::InputArcId aid : transition.input_arcs) {
    const ir::InputArcNode& arc = net.input_arc(aid);
    if (!arc.alive) continue;
    const MissionTokens& tokens = editor.state().tokens(arc.mission);
    if (arc.action == ir::RemoveAction::All) {
      std::vector<std::int32_t> all;
      all.reserve(tokens.total);
      for (const auto& set : tokens.by_status) all.insert(all.end(), set.begin(), set.end());
      std::sort(all.begin(), all.end());  // oldest first, for a deterministic report
      for (std::int32_t index : all) remove_token(editor, index, firing);
    } else if (std::int32_t index = token_to_remove(tokens, arc.condition); index >= 0) {
      remove_token(editor, index, firing);
    }
    if (arc.clear_signal) {
      if (const auto* s = std::get_if<ast::SignalCondition>(&arc.condition.test)) {
        firing.cleared.push_back(s->name.text);
      }
    }
  }
  for (ir::OutputArcId aid : transition.output_arcs) {
    const ir::OutputArcNode& arc = net.output_arc(aid);
    if (!arc.alive) continue;
    TaskId id = editor.create_task(editor.fresh_task_id(), arc.mission, now, true, Location{},
                                   placement(editor.state(), arc.mission));
    const TaskEntry& task = editor.state().task(id);
    firing.created.push_back(CreatedTask{id, task.id, task.mission_id, task.placed_at});
  }
  editor.set_last_fired(tid, now);
  return firing;
}

}  // namespace

std::optional<GeoPoint> placement(const CslState& state, ir::MissionId mission) {
  const ir::MissionNode& node = state.net().mission(mission);
  if (!node.primitive || !node.primitive->at_signal) return std::nullopt;
  const SignalValue* signal = state.signal(node.primitive->at_signal->text);
  return signal != nullptr ? signal->point : std::nullopt;
}

bool can_place(const CslState& state, ir::MissionId mission) {
  const ir::MissionNode& node = state.net().mission(mission);
  if (!node.primitive || !node.primitive->at_signal) return true;
  return placement(state, mission).has_value();
}

bool arc_holds(const CslState& state, ir::InputArcId id, double now) {
  const ir::Net& net = state.net();
  const ir::InputArcNode& arc = net.input_arc(id);
  if (const auto* signal = std::get_if<ast::SignalCondition>(&arc.condition.test)) {
    return state.signal_set(signal->name.text);
  }
  if (const auto* timer = std::get_if<ast::TimerCondition>(&arc.condition.test)) {
    double ref = arc.since;
    if (const auto& fired = net.transition(arc.transition).last_fired) ref = std::max(ref, *fired);
    return now - ref >= timer->seconds - kTimeSlack;
  }
  const auto& status = std::get<ast::StatusCondition>(arc.condition.test);
  const MissionTokens& tokens = state.tokens(arc.mission);
  std::size_t with_status = tokens.count(status.status);
  if (status.scope == ir::Scope::Task) return with_status > 0;
  return tokens.total > 0 && with_status == tokens.total;
}

bool is_enabled(const CslState& state, TransitionId id, double now) {
  const ir::Net& net = state.net();
  const ir::TransitionNode& transition = net.transition(id);
  if (!transition.alive) return false;
  bool any = false;
  for (ir::InputArcId arc : transition.input_arcs) {
    if (!net.input_arc(arc).alive) continue;
    if (!arc_holds(state, arc, now)) return false;
    any = true;
  }
  if (!any) return false;
  for (ir::OutputArcId arc : transition.output_arcs) {
    const ir::OutputArcNode& out = net.output_arc(arc);
    if (out.alive && !can_place(state, out.mission)) return false;
  }
  return true;
}

std::vector<Firing> fire(CslState& state, double now, int max_firings,
                         std::vector<SignalChange>* signal_changes) {
  std::vector<Firing> out;
  auto count = static_cast<std::int32_t>(state.net().transition_count());
  if (count == 0 || max_firings <= 0) return out;
  StateEditor editor(state, nullptr);
  std::int32_t start = state.round_robin_start() % count;
  // One pass over all transitions: each fires at most once per call.
  for (std::int32_t step = 0; step < count; ++step) {
    TransitionId id((start + step) % count);
    if (!is_enabled(state, id, now)) continue;
    out.push_back(fire_one(editor, id, now));
    editor.set_round_robin((id.index + 1) % count);
    if (static_cast<int>(out.size()) >= max_firings) break;
  }
  // The clears, after every firing of the step: each firing saw the signals as they were
  // at the step's start (docs/SEMANTICS.md section 10).
  for (const Firing& firing : out) {
    for (const std::string& name : firing.cleared) {
      SignalUpdate clear{name, false, std::nullopt, "firing " + firing.transition_id, {}};
      if (auto change = apply_signal(state, clear, now)) {
        change->by_firing = true;
        if (signal_changes != nullptr) signal_changes->push_back(std::move(*change));
      }
    }
  }
  return out;
}

}  // namespace csl::runtime
