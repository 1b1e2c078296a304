#pragma once
// The rows of the engine's journal (journal.h), as plain data.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ir/vocabulary.h"
#include "runtime/core/ccs_report.h"
#include "runtime/core/signals.h"

namespace csl::runtime {

// What a journal was started with; a restart must agree with it.
struct JournalSetup {
  std::string initial_name;  // the --initial path as given; empty: the Null controller
  std::string initial_text;  // its whole text (replayed on recovery)
  double period = 0;
  std::string rpl_dir;  // absolute
  // The CCS port's setup (EngineConfig::port_setup): a restart with another is refused.
  // Empty for a port without one, and in a journal from before it.
  std::string ccs_setup;
};

struct JournalProgress {
  std::int64_t next_cycle = 0;  // the first cycle not yet committed
  std::int64_t next_rpl = 1;    // the next RPL number expected
};

// One RPL file's outcome.
struct PatchRecord {
  std::int64_t number = 0;
  std::string file;  // "N.xml"
  std::string hash;  // content_hash of the text; empty when unreadable
  bool applied = false;
  std::optional<std::int64_t> failed_command;  // 1-based, when a command was at fault
  std::string diagnostics;                     // clang-style text (warnings too)
  std::int64_t cycle = 0;
  double time = 0;
  std::string text;  // the file's text (kept whenever it was read: recovery replays it)
  std::string author;  // who submitted it (the server's user); empty: not known
};

struct TaskRef {
  std::string task;
  std::string mission;
  std::optional<GeoPoint> point;  // a created task placed at a signal (journaled as lat, lon)
};

struct FiringRecord {
  std::string transition;
  std::vector<TaskRef> removed;  // tokens removed (the task each belonged to)
  std::vector<TaskRef> created;  // tasks created, each with a token
};

// A line of the task history: creation (from empty) or a status change.
struct TaskEventRecord {
  std::string task;
  std::string mission;
  std::optional<ir::TaskStatus> from;  // empty: the task was created
  ir::TaskStatus to = ir::TaskStatus::Todo;
  std::string agent;
  std::string cause;  // "initial", "patch", "firing", "ccs"
  double time = 0;
};

// A timed patch the engine wrote into the RPL folder (EngineConfig::timed_patches):
// `index` is its place in the schedule (time order), `number` the N of the N.xml it was
// written as. Journaled before the file is written, so a restart writes each exactly once.
struct SubmissionRecord {
  std::int64_t index = 0;
  std::int64_t number = 0;
  std::string source;  // where its text came from (the --patch FILE), for people
  double time = 0;     // the cycle time it was submitted at
};

// Everything one cycle did, committed in one transaction.
struct CycleRecord {
  std::int64_t cycle = 0;
  double time = 0;
  std::optional<PatchRecord> patch;
  std::vector<FiringRecord> firings;
  std::optional<CcsReport> report;  // journaled when it carried anything
  std::vector<TaskEventRecord> task_events;
  std::vector<SubmissionRecord> submissions;
  // Signal updates taken in at the cycle's start, then the clears of its firings.
  std::vector<SignalChange> signals;
  std::int64_t next_rpl = 1;  // after this cycle
};

}  // namespace csl::runtime
