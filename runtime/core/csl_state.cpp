#include "runtime/core/csl_state.h"

#include "ir/checker.h"
#include "runtime/core/state_editor.h"

namespace csl::runtime {

std::optional<CslState> CslState::load(const ast::MclDocument& document, double now,
                                       Diagnostics& diagnostics, std::size_t max_depth) {
  std::optional<ir::LoadedController> loaded = ir::check_mcl(document, diagnostics, max_depth);
  if (!loaded) return std::nullopt;
  CslState state;
  state.net_ = std::move(loaded->net);
  for (std::size_t i = 0; i < state.net_.input_arc_count(); ++i) {
    state.net_.set_arc_since(ir::InputArcId(static_cast<std::int32_t>(i)), now);
  }
  state.mission_tokens_.resize(state.net_.mission_count());
  state.mission_tasks_.resize(state.net_.mission_count());
  StateEditor editor(state, nullptr);
  for (ir::InitialTask& t : loaded->tasks) {
    editor.create_task(std::move(t.id), t.mission, now, t.token, t.location);
  }
  return state;
}

TaskId CslState::find_task(std::string_view id) const {
  auto it = task_ids_.find(id);
  return it == task_ids_.end() ? TaskId::none() : it->second;
}

const SignalValue* CslState::signal(std::string_view name) const {
  auto it = signals_.find(name);
  return it == signals_.end() ? nullptr : &it->second;
}

bool CslState::signal_set(std::string_view name) const {
  const SignalValue* s = signal(name);
  return s != nullptr && s->set;
}

const MissionTokens& CslState::tokens(MissionId mission) const {
  static const MissionTokens kEmpty;  // immutable: not mutable global state
  if (!mission.valid() || mission.slot() >= mission_tokens_.size()) return kEmpty;
  return mission_tokens_[mission.slot()];
}

const std::vector<TaskId>& CslState::tasks_of(MissionId mission) const {
  static const std::vector<TaskId> kEmpty;
  if (!mission.valid() || mission.slot() >= mission_tasks_.size()) return kEmpty;
  return mission_tasks_[mission.slot()];
}

}  // namespace csl::runtime
