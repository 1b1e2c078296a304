#pragma once
// The CSL state (r, t, a) of docs/SEMANTICS.md section 3: the controller (a Net), the
// Task_State (every task ever created, terminal ones kept forever), the Token_State
// (a flag on each task) and the latest Resource_State. Pure data plus O(1) queries;
// the operations are free functions: apply_patch (patch.h), fire (firing.h),
// apply_ccs_report (ccs.h), and the exports (export.h).
//
// Task ids are their own id space. Ids the engine creates are fresh for the whole run:
// decimal numbers from a counter starting at 1 that skips every id in use (tasks are
// never removed, so "in use" is "ever used"); see docs/SEMANTICS.md.
#include <array>
#include <map>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ir/ast.h"
#include "ir/ids.h"
#include "ir/net.h"
#include "ir/state_documents.h"
#include "ir/vocabulary.h"
#include "runtime/core/signals.h"
#include "support/diagnostics.h"

namespace csl::runtime {

using ir::MissionId;
using ir::TaskId;
using ir::TransitionId;

// One task. TaskId order is creation order ("the oldest task" of section 4).
struct TaskEntry {
  std::string id;
  MissionId mission;       // stays set after the mission is deleted (a tombstone)
  std::string mission_id;  // the mission's id string when the task was created
  double creation_time = 0;
  ir::TaskStatus status = ir::TaskStatus::Todo;
  double status_time = 0;
  std::string agent;  // empty: none
  int step = -1;
  double cost = 0;
  bool token = false;
  std::size_t last_change = 0;  // 1 + its last position in the change log
  Location location;            // the TOKEN/TASK that created it; unknown for firings
  // A task of an `at signal` mission: the signal's point when the task was created
  // (docs/SEMANTICS.md section 10); it keeps it.
  std::optional<GeoPoint> placed_at;
};

// The tokened tasks of one mission, by status, each set ordered by TaskId (= age).
struct MissionTokens {
  std::array<std::set<std::int32_t>, 4> by_status;
  std::size_t total = 0;
  [[nodiscard]] std::size_t count(ir::TaskStatus s) const {
    return by_status[static_cast<std::size_t>(s)].size();
  }
};

// A task status change, for the journal.
struct StatusChange {
  TaskId task;
  std::string task_id;
  ir::TaskStatus from = ir::TaskStatus::Todo;
  ir::TaskStatus to = ir::TaskStatus::Todo;
  double time = 0;
  std::string agent;  // the agent after the change (for assigned), or the one released
};

// A position in the task change log (task_state_since in export.h).
struct TaskChangeMark {
  std::size_t position = 0;
};

class CslState {
 public:
  // The Null controller: nothing at all.
  CslState() = default;
  // The same, with the depth limit of the run's patches (ir/net_limits.h).
  static CslState null_controller(std::size_t max_depth) {
    CslState state;
    state.net_.set_max_depth(max_depth);
    return state;
  }
  // Checks and loads a controller document; its elements count as added at `now`
  // (0 for the initial controller, section 4 "the clock"). Empty on error. max_depth:
  // how deep missions may nest, now and after every patch (ir/net_limits.h).
  static std::optional<CslState> load(const ast::MclDocument& document, double now,
                                      Diagnostics& diagnostics,
                                      std::size_t max_depth = ir::kDefaultMaxMissionDepth);

  [[nodiscard]] const ir::Net& net() const { return net_; }

  [[nodiscard]] std::size_t task_count() const { return tasks_.size(); }
  [[nodiscard]] const TaskEntry& task(TaskId id) const { return tasks_[id.slot()]; }
  [[nodiscard]] TaskId find_task(std::string_view id) const;

  // Tokened tasks of a mission (empty for unknown/dead/composite missions).
  [[nodiscard]] const MissionTokens& tokens(MissionId mission) const;
  [[nodiscard]] std::size_t token_count() const { return token_count_; }
  // Every task ever created in a mission, in creation order.
  [[nodiscard]] const std::vector<TaskId>& tasks_of(MissionId mission) const;

  [[nodiscard]] const ir::ResourceState& resources() const { return resources_; }
  // The signal of that name; null when no source ever set it (it is then false).
  [[nodiscard]] const SignalValue* signal(std::string_view name) const;
  [[nodiscard]] bool signal_set(std::string_view name) const;
  [[nodiscard]] const std::map<std::string, SignalValue, std::less<>>& signals() const { return signals_; }
  [[nodiscard]] TaskChangeMark change_mark() const { return TaskChangeMark{change_log_.size()}; }
  [[nodiscard]] const std::vector<TaskId>& change_log() const { return change_log_; }
  [[nodiscard]] std::uint64_t fresh_counter() const { return next_fresh_; }
  // Index of the transition the next scan starts at (round robin).
  [[nodiscard]] std::int32_t round_robin_start() const { return rr_start_; }

 private:
  friend class StateEditor;  // runtime/core/state_editor.h: every mutation goes through it

  ir::Net net_;
  std::vector<TaskEntry> tasks_;
  struct StringHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const noexcept { return std::hash<std::string_view>{}(s); }
  };
  std::unordered_map<std::string, TaskId, StringHash, std::equal_to<>> task_ids_;
  std::vector<MissionTokens> mission_tokens_;  // indexed by MissionId
  std::vector<std::vector<TaskId>> mission_tasks_;  // indexed by MissionId, creation order
  std::size_t token_count_ = 0;
  ir::ResourceState resources_;
  std::map<std::string, SignalValue, std::less<>> signals_;
  std::vector<TaskId> change_log_;  // tasks created or changed, in order
  std::uint64_t next_fresh_ = 1;
  std::int32_t rr_start_ = 0;
};

}  // namespace csl::runtime
