#pragma once
// The execution engine: the paper's Publisher (section IV.A, docs/SEMANTICS.md section 6)
// over the pure core, with the RPL folder, the journal and the output documents.
//
// Each cycle k, at time k x period: (1) the next expected RPL file, if present, applied
// all or nothing (or rejected, with N.xml.rejected.txt beside it); (2) at most
// max_firings enabled transitions fired; (3) the changed Task_State published to the CCS
// port and its report taken in. Then the cycle's events are committed to the journal in
// one transaction and the output documents refreshed. docs/ENGINE.md has the details.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "runtime/core/csl_state.h"
#include "runtime/engine/atomic_file.h"
#include "runtime/engine/ccs_port.h"
#include "runtime/engine/clock.h"
#include "runtime/engine/cycle_timer.h"
#include "runtime/engine/file_lock.h"
#include "runtime/engine/journal.h"
#include "runtime/engine/outputs.h"
#include "runtime/engine/patch_reviewer.h"
#include "runtime/engine/progress.h"
#include "runtime/engine/recovery.h"
#include "runtime/engine/rpl_folder.h"
#include "runtime/engine/signal_source.h"
#include "runtime/engine/state_observer.h"
#include "runtime/engine/timed_patches.h"
#include "support/source.h"

namespace csl::runtime {

struct EngineConfig {
  std::optional<std::string> initial_path;  // empty: the Null controller
  std::string rpl_dir;
  std::string out_dir;
  double period = kDefaultPeriod;
  int max_firings = 1;  // per cycle (the paper: 1)
  // A cycle that did nothing is committed (the progress row only) at most this often, in
  // wall-clock seconds; the cycles in between are simply redone after a crash, which is
  // harmless because nothing happened in them.
  double idle_commit_seconds = 1.0;
  // false: the journal does not fsync (synchronous=OFF): a committed cycle survives
  // kill -9 but not power loss. For tests and benchmarks; pair it with a FileWriter in
  // SyncMode::None.
  bool sync = true;
  // Reviews every patch before it takes effect (patch_reviewer.h; not owned, outlives the
  // engine). cslrun passes the pre-patch check (analysis/prepatch_reviewer.h); none: each
  // patch is applied as it is.
  PatchReviewer* reviewer = nullptr;
  // The RPL folder's size limits (rpl_folder.h): the largest patch read, the longest
  // rejection file written.
  RplFolderLimits rpl_limits;
  // Patches the engine writes into its RPL folder at given times (timed_patches.h).
  std::vector<TimedPatch> timed_patches;
  // Non-empty: why the CCS port cannot continue a run from the journal ("the simulated
  // fleet would start again from its file"); a journal with committed cycles is then
  // refused with this reason.
  std::string port_cannot_resume;
  // What the CCS port was set up with, as option -> value (the simulated fleet: its
  // vehicles, --ccs, --allocator, --seed, ...). Journaled at the start of a run; a restart
  // whose setup differs is refused, naming the first option that differs, before anything
  // is read, written or submitted. Empty: nothing to compare.
  std::map<std::string, std::string> port_setup;
  // Size limits of the initial controller, also when a restart reads it back from the
  // journal (cslrun --max-bytes, --max-elements, --max-tokens; docs/XML.md).
  frontend::ReadOptions input;
  // Sees the state after start-up and after every cycle (state_observer.h; not owned,
  // outlives the engine). None: nothing is published.
  StateObserver* observer = nullptr;
  // The author journaled with patch N (e.g. the operator who submitted it over the
  // server), given N and the text read from N.xml (so that a file another writer put at
  // the number a submitter meant to use is credited to no one); none, or an empty answer:
  // no author. Called on the engine's thread in the cycle that reads N: it must not wait
  // for another thread.
  std::function<std::string(std::int64_t number, std::string_view text)> patch_author;
  // Where signals come from (signal_source.h; not owned, outlive the engine), polled in
  // this order at the start of every cycle (docs/ENGINE.md, "Signals").
  std::vector<SignalSource*> signal_sources;
  // At most this many distinct signals in the state (cslrun --max-signals): an update
  // naming a new signal past it is refused, so no source can grow the state without end.
  std::size_t max_signals = 1000;
  // Where the output documents are written (outputs.h; docs/ENGINE.md, "Outputs").
  // InCycle (the default, for tests, cslexp and other in-process runs): in the cycle, which
  // fails on a failed write. Background (cslrun): on a writer thread, so the cycle does no
  // output I/O; a failed write ends the run at the start of the next cycle (or at the end
  // of the run), and finish() waits until every file holds its last text. The FileWriter
  // is then called from that thread too, while the engine uses it for rejection files.
  OutputWrites output_writes = OutputWrites::InCycle;
};

class Engine {
 public:
  struct OpenResult {
    std::unique_ptr<Engine> engine;  // null on failure
    std::string error;               // what went wrong, ready to print
  };
  // Takes the folder locks, opens (or creates) the journal, loads the initial controller
  // or recovers the state from the journal, and writes the output documents.
  static OpenResult open(const EngineConfig& config, CcsPort& port, FileWriter& writer);

  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;
  ~Engine();

  // Runs the next cycle. false with `error` on a failure the run cannot go on after
  // (journal or output write; with OutputWrites::Background a write that failed since the
  // previous cycle, reported before this one does anything); the journal then holds every
  // cycle before this one.
  bool run_cycle(std::string& error);
  // Runs cycles paced by `clock` until the cycle `last_cycle` (inclusive; nullopt: no
  // end) has run or `stop` becomes true, calling `on_status` after each; then finish().
  bool run(Clock& clock, std::optional<std::int64_t> last_cycle, const std::atomic<bool>* stop,
           const std::function<void(const EngineStatus&)>& on_status, std::string& error);
  // The same, and also ends when `keep_going` (called after each cycle) returns false.
  bool run_while(Clock& clock, std::optional<std::int64_t> last_cycle,
                 const std::atomic<bool>* stop,
                 const std::function<bool(const EngineStatus&)>& keep_going, std::string& error);
  // Commits the progress of idle cycles and waits until the outputs are written (with
  // OutputWrites::InCycle they are after every cycle); false on a failure of either.
  bool finish(std::string& error);

  [[nodiscard]] const CslState& state() const { return state_; }
  [[nodiscard]] std::int64_t next_cycle() const { return next_cycle_; }
  [[nodiscard]] std::int64_t next_rpl() const { return next_rpl_; }
  [[nodiscard]] bool recovered() const { return recovered_; }
  [[nodiscard]] const RecoveryStats& recovery_stats() const { return recovery_; }
  // The status after the last cycle (for progress lines).
  [[nodiscard]] EngineStatus status();
  [[nodiscard]] Journal& journal() { return *journal_; }
  [[nodiscard]] const TimedPatches& timed_patches() const { return timed_; }
  // How long this process's cycles took, each from its start to after the observer
  // returned (cycle_timer.h).
  [[nodiscard]] CycleTimes cycle_times() const { return cycle_timer_->summary(); }
  // The CPU time the engine's thread used in those cycles (same histogram).
  [[nodiscard]] CycleTimes cycle_cpu_times() const { return cycle_cpu_timer_->summary(); }

 private:
  Engine(const EngineConfig& config, CcsPort& port, FileWriter& writer);
  bool start(std::string& error);
  bool commit(const CycleRecord& record, std::string& error);
  void count_events(const std::vector<TaskEventRecord>& events);
  void recount_tasks();
  void notify(const CycleRecord* record, OutputChanges changes);
  void take_signals(double now, CycleRecord& record);

  EngineConfig config_;
  CcsPort& port_;
  FileWriter& writer_;
  std::optional<FolderLock> out_lock_, rpl_lock_;
  std::optional<Journal> journal_;
  SourceManager sources_;
  CslState state_;
  RplFolder folder_;
  TimedPatches timed_;
  OutputWriter outputs_;

  std::int64_t next_cycle_ = 0;
  std::int64_t next_rpl_ = 1;
  std::int64_t committed_cycles_ = 0;  // next_cycle as of the last commit
  std::chrono::steady_clock::time_point last_commit_;
  TaskChangeMark mark_;
  bool first_publish_ = true;
  bool recovered_ = false;
  RecoveryStats recovery_;

  EngineStatus status_;
  bool next_file_absent_ = false;
  // Shared with the observer, which may read them from its own threads (state_observer.h).
  std::shared_ptr<CycleTimer> cycle_timer_ = std::make_shared<CycleTimer>();
  std::shared_ptr<CycleTimer> cycle_cpu_timer_ = std::make_shared<CycleTimer>();
};

}  // namespace csl::runtime
