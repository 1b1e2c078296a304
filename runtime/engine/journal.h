#pragma once
// The engine's durable record: an SQLite database (journal.sqlite in --out, WAL mode,
// synchronous=FULL). The engine is event sourced: the core is deterministic, so the
// journal keeps the inputs (the initial controller's text, each applied patch's text
// with its cycle, each cycle's firings and CCS report) and recovery replays them into a
// fresh CslState (recovery.h). It also keeps what a person asks afterwards: every
// patch's outcome with its diagnostics, every firing, and the task history.
//
// Every cycle that did something is written by commit_cycle() in one transaction with
// the progress row (next cycle, next RPL number); a crash loses at most the cycle in
// flight, which the restarted engine does again. Schema: docs/ENGINE.md.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runtime/engine/journal_records.h"
#include "runtime/engine/sqlite_db.h"

namespace csl::runtime {

// One replayable step, in journal order (cycle, then patch, firings, report).
struct ReplayStep {
  enum class Kind { Signal, Patch, Firings, Report };
  Kind kind = Kind::Patch;
  std::int64_t cycle = 0;
  double time = 0;
  // Patch: the file name and text, and whether it was applied (a rejected file that was
  // read is replayed into the SourceManager only, so source ids stay as they were).
  // Firings: the transitions that fired, in order.
  std::int64_t number = 0;
  std::string file;
  std::string text;
  bool applied = false;
  std::vector<std::string> transitions;
  CcsReport report;  // Report
  SignalUpdate signal;  // Signal: an update a source delivered (clears by firings are not replayed)
};

// Every value read back is checked (types, ranges, finite numbers, file names): a damaged
// or hand-edited journal is a located error ("journal.sqlite: meta.period 'abc' is not
// ..."), never a crash or a silent default.
class Journal {
 public:
  static constexpr int kSchemaVersion = 2;
  // PRAGMA application_id of every journal ("CSLJ"): a file without it is not adopted.
  static constexpr std::int32_t kApplicationId = 0x43534C4A;

  // Opens the journal at `path`, or creates it when there is no file there (built under a
  // temporary name and linked into place, so a crash never leaves half a journal).
  // nullopt with `error` on failure: an unwritable folder, and a file that is not a
  // journal of this version (empty, a symbolic link, not SQLite, another program's
  // database, another schema) is refused rather than adopted. sync false:
  // synchronous=OFF, which survives kill -9 but not power loss (tests and benchmarks).
  static std::optional<Journal> open(const std::string& path, bool sync, std::string& error);

  Journal(Journal&&) noexcept = default;
  Journal& operator=(Journal&&) noexcept = default;
  ~Journal() = default;

  // The setup it was started with; nullopt for a journal never initialized (`error`
  // empty) or a damaged one (`error` says which value).
  [[nodiscard]] std::optional<JournalSetup> setup(std::string& error);
  // Records the setup and the initial tasks, with progress (0, 1), in one transaction.
  bool initialize(const JournalSetup& setup, const std::vector<TaskEventRecord>& initial_tasks,
                  std::string& error);
  [[nodiscard]] std::optional<JournalProgress> progress(std::string& error);
  // The timed patches submitted so far, in index order.
  [[nodiscard]] std::optional<std::vector<SubmissionRecord>> submissions(std::string& error);

  // Commits the cycle in one transaction. A record holding a number that is not finite
  // (a NaN time, cost or position) is refused before anything is written.
  bool commit_cycle(const CycleRecord& cycle, std::string& error);

  // Calls `step` for every replayable step in order. A step that returns false stops the
  // replay (it sets `error`), and replay returns false.
  bool replay(const std::function<bool(const ReplayStep&)>& step, std::string& error);

  // Counts for progress lines after a restart.
  struct Totals {
    std::int64_t applied = 0;
    std::int64_t rejected = 0;
    std::int64_t firings = 0;
  };
  [[nodiscard]] Totals totals();

  // The key of the last update of each signal that `source` delivered (name -> key),
  // for SignalSource::resume; nullopt with `error` on a damaged journal.
  [[nodiscard]] std::optional<std::map<std::string, std::string>> last_signal_keys(
      const std::string& source, std::string& error);

  [[nodiscard]] sql::Database& database() { return db_; }

 private:
  explicit Journal(sql::Database db) : db_(std::move(db)) {}
  bool insert_task_events(const std::vector<TaskEventRecord>& events, std::int64_t cycle,
                          std::string& error);
  sql::Database db_;
};

}  // namespace csl::runtime
