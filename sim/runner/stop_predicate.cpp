#include "sim/runner/stop_predicate.h"

#include <variant>

#include "runtime/core/firing.h"

namespace csl::sim_runner {
namespace {

bool open_travel_task(const runtime::CslState& state) {
  const ir::Net& net = state.net();
  for (std::size_t i = 0; i < state.task_count(); ++i) {
    const runtime::TaskEntry& task = state.task(runtime::TaskId(static_cast<std::int32_t>(i)));
    if (ir::is_terminal(task.status) || !task.mission.valid()) continue;
    const ir::MissionNode& mission = net.mission(task.mission);
    if (mission.alive && mission.primitive && mission.primitive->behavior == ir::Behavior::Travel) {
      return true;
    }
  }
  return false;
}

// A timer arc not yet expired, every other live arc holding: time alone will enable it.
bool timer_will_enable(const runtime::CslState& state, const ir::TransitionNode& transition,
                       double now) {
  const ir::Net& net = state.net();
  bool waiting_timer = false;
  for (ir::InputArcId id : transition.input_arcs) {
    const ir::InputArcNode& arc = net.input_arc(id);
    if (!arc.alive) continue;
    const bool holds = runtime::arc_holds(state, id, now);
    if (std::holds_alternative<ast::TimerCondition>(arc.condition.test)) {
      waiting_timer = waiting_timer || !holds;
    } else if (!holds) {
      return false;
    }
  }
  return waiting_timer;
}

}  // namespace

bool quiescent(const runtime::CslState& state, double now, QuiescenceOptions options) {
  if (options.vehicles_available && open_travel_task(state)) return false;
  const ir::Net& net = state.net();
  for (std::size_t i = 0; i < net.transition_count(); ++i) {
    const ir::TransitionId id(static_cast<std::int32_t>(i));
    const ir::TransitionNode& transition = net.transition(id);
    if (!transition.alive) continue;
    if (runtime::is_enabled(state, id, now) || timer_will_enable(state, transition, now)) {
      return false;
    }
  }
  return true;
}

}  // namespace csl::sim_runner
