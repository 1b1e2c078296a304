#pragma once
// What happened in a simulator run, from the engine's journal (the task history: every
// creation and status change with its time and agent) and the fleet: per task its
// mission, creation, assignment (to whom), done or cancelled time; per vehicle the
// distance flown and the tasks it did. Written as summary.txt and printed; tracks.kml
// beside it for Google Earth.
#include <optional>
#include <string>
#include <vector>

#include "ir/state_documents.h"
#include "ir/vocabulary.h"
#include "runtime/engine/journal_records.h"
#include "runtime/engine/sqlite_db.h"
#include "sim/runner/fleet_port.h"

namespace csl::sim_runner {

// One row of the journal's task_events table.
struct HistoryEvent {
  std::string task;
  std::string mission;
  std::optional<ir::TaskStatus> from;  // empty: created
  ir::TaskStatus to = ir::TaskStatus::Todo;
  std::string agent;
  std::string cause;  // initial, patch, firing, ccs
  double time = 0;
};

// The task history in journal order.
std::optional<std::vector<HistoryEvent>> read_task_history(runtime::sql::Database& journal,
                                                           std::string& error);

struct TaskSummary {
  std::string task;
  std::string mission;
  double created = 0;
  std::optional<double> assigned;  // the last assignment
  std::string agent;               // to whom
  std::optional<double> ended;     // done or cancelled
  ir::TaskStatus status = ir::TaskStatus::Todo;
  int assignments = 0;             // how often it was assigned (re-allocations count)
};
std::vector<TaskSummary> summarise_tasks(const std::vector<HistoryEvent>& history);
// summary.txt's task table ("tasks", its header, one row per task); also `cslc state`'s.
std::string format_task_table(const std::vector<TaskSummary>& tasks);

struct RunFacts {
  double end_time = 0;
  double wall_seconds = 0;
  std::string allocator;  // Allocator::describe()
  std::vector<runtime::SubmissionRecord> patches;  // the timed patches the engine submitted
};
std::string format_summary(const std::vector<TaskSummary>& tasks, const FleetPort& port,
                           const RunFacts& facts);

}  // namespace csl::sim_runner
