// The Publisher cycle (docs/SEMANTICS.md section 6) and the run loop.
#include "runtime/engine/engine.h"

#include <fmt/format.h>

#include <cmath>

#include "runtime/core/ccs.h"
#include "runtime/core/export.h"
#include "runtime/core/firing.h"
#include "runtime/engine/core_records.h"
#include "runtime/engine/patch_intake.h"
#include "runtime/engine/report_codec.h"

namespace csl::runtime {

bool Engine::run_cycle(std::string& error) {
  const auto started = std::chrono::steady_clock::now();
  const auto cpu_started = thread_cpu_time();
  // A background output write that failed since the previous cycle ends the run here,
  // before this cycle reads, fires or commits anything.
  if (!outputs_.check(error)) return false;
  const std::int64_t k = next_cycle_;
  const double now = cycle_time(k, config_.period);
  CycleRecord record;
  record.cycle = k;
  record.time = now;
  OutputChanges changes;
  status_.event.clear();

  // (0) Signals: every source's updates, so that the firing step sees them.
  take_signals(now, record);

  // (1) The next expected RPL file, at most one per cycle.
  RplPoll poll = folder_.poll(next_rpl_);
  next_file_absent_ = poll.status == RplPoll::Status::Absent;
  if (!next_file_absent_) {
    PatchIntake intake = take_patch(state_, sources_, poll, k, now, config_.reviewer);
    if (config_.patch_author) {
      intake.record.author = config_.patch_author(poll.number, intake.record.text);
    }
    if (intake.record.applied) {
      changes.state = true;
      ++status_.applied;
      status_.event = "applied " + poll.name;
    } else {
      ++status_.rejected;
      WriteResult written = folder_.write_rejection(writer_, poll.number, intake.rejection_text);
      status_.event = written.ok
                          ? fmt::format("rejected {} (see {}.rejected.txt)", poll.name, poll.name)
                          : fmt::format("rejected {} (its diagnostics are in the journal only: {})",
                                        poll.name, written.error);
    }
    record.task_events = std::move(intake.events);
    record.patch = std::move(intake.record);
    ++next_rpl_;
  }

  // (2) At most max_firings enabled transitions.
  for (const Firing& firing : fire(state_, now, config_.max_firings, &record.signals)) {
    record.firings.push_back(firing_record(firing));
    append_firing_events(firing, now, record.task_events);
    changes.state = true;
  }
  status_.firings += static_cast<std::int64_t>(record.firings.size());

  // (3) Publish what changed (everything, the first time) and take in the CCS's report.
  ir::TaskState published =
      first_publish_ ? task_state(state_, now) : task_state_since(state_, mark_, now);
  port_.publish(published);
  mark_ = state_.change_mark();
  first_publish_ = false;
  CcsReport report = port_.collect();
  // A record with a NaN or an infinity is dropped before it is applied, so the journal
  // (which cannot hold one) stores exactly what was applied.
  drop_non_finite_records(report);
  if (!report.task_updates.empty() || report.resources) {
    CcsApplyResult applied = apply_ccs_report(state_, report, now);
    append_ccs_events(state_, applied, record.task_events);
    changes.state = changes.state || !report.task_updates.empty();
    changes.resources = report.resources.has_value();
    record.report = std::move(report);
  }

  // Timed patches due: numbered now, journaled with the cycle, written after the commit.
  record.submissions = timed_.take_due(now, folder_, next_rpl_);

  record.next_rpl = next_rpl_;
  count_events(record.task_events);
  next_cycle_ = k + 1;
  status_.cycle = k;
  status_.time = now;
  status_.next_rpl = next_rpl_;

  const bool eventful = record.patch || !record.firings.empty() || record.report ||
                        !record.submissions.empty() || !record.signals.empty();
  const auto since_commit = std::chrono::steady_clock::now() - last_commit_;
  if (eventful || std::chrono::duration<double>(since_commit).count() >=
                      config_.idle_commit_seconds) {
    if (!commit(record, error)) return false;
  }
  if (!timed_.write(record.submissions, folder_, config_.sync ? SyncMode::Full : SyncMode::None,
                    error)) {
    return false;
  }
  if (!outputs_.refresh(state_, now, changes, error)) return false;
  notify(&record, changes);
  cycle_timer_->record(std::chrono::steady_clock::now() - started);
  cycle_cpu_timer_->record(thread_cpu_time() - cpu_started);
  return true;
}

void Engine::take_signals(double now, CycleRecord& record) {
  for (SignalSource* source : config_.signal_sources) {
    for (SignalUpdate& update : source->poll(now)) {
      if (auto bad = signal_update_error(update)) {
        status_.event = fmt::format("refused a signal from {}: {}", source->name(), *bad);
        continue;
      }
      if (state_.signal(update.name) == nullptr && state_.signals().size() >= config_.max_signals) {
        status_.event = fmt::format("refused a signal from {}: '{}' would be signal {}, past --max-signals {}",
                                    source->name(), update.name, state_.signals().size() + 1,
                                    config_.max_signals);
        continue;
      }
      if (auto change = apply_signal(state_, update, now)) {
        status_.event = fmt::format("signal {} {} ({})", change->name,
                                    change->value ? "set" : "cleared", change->source);
        record.signals.push_back(std::move(*change));
      } else {  // changed nothing: journaled for its key only
        SignalChange same;
        same.name = update.name;
        same.value = update.value;
        same.source = update.source;
        same.key = update.key;
        same.time = now;
        same.changed = false;
        if (const SignalValue* s = state_.signal(update.name)) same.point = s->point;
        record.signals.push_back(std::move(same));
      }
    }
  }
}

void Engine::notify(const CycleRecord* record, OutputChanges changes) {
  if (config_.observer == nullptr) return;
  CycleView view{record != nullptr ? record->cycle : next_cycle_ - 1,
                 status_.time,
                 state_,
                 changes.state,
                 changes.resources,
                 record,
                 {outputs_.controller_text(), outputs_.tasks_text(), outputs_.resources_text(),
                  outputs_.tokens_text()},
                 next_rpl_,
                 cycle_timer_,
                 cycle_cpu_timer_};
  config_.observer->published(view);
}

bool Engine::commit(const CycleRecord& record, std::string& error) {
  if (!journal_->commit_cycle(record, error)) return false;
  committed_cycles_ = record.cycle + 1;
  last_commit_ = std::chrono::steady_clock::now();
  return true;
}

void Engine::count_events(const std::vector<TaskEventRecord>& events) {
  for (const TaskEventRecord& e : events) {
    if (e.from) --status_.tasks[static_cast<std::size_t>(*e.from)];
    ++status_.tasks[static_cast<std::size_t>(e.to)];
  }
}

bool Engine::finish(std::string& error) {
  if (committed_cycles_ < next_cycle_) {
    CycleRecord idle;  // the progress row only
    idle.cycle = next_cycle_ - 1;
    idle.time = cycle_time(idle.cycle, config_.period);
    idle.next_rpl = next_rpl_;
    if (!commit(idle, error)) return false;
  }
  // The outputs are already rendered: start-up wrote all four and every cycle rendered
  // those whose inputs changed (rendering a 100,000-mission controller again here took a
  // fifth of a short run's time, to write the same text). What remains is to wait for the
  // writer thread, so that every file holds its last text when the run ends.
  return outputs_.flush(error);
}

bool Engine::run(Clock& clock, std::optional<std::int64_t> last_cycle,
                 const std::atomic<bool>* stop,
                 const std::function<void(const EngineStatus&)>& on_status, std::string& error) {
  return run_while(
      clock, last_cycle, stop,
      [&](const EngineStatus& status) {
        if (on_status) on_status(status);
        return true;
      },
      error);
}

bool Engine::run_while(Clock& clock, std::optional<std::int64_t> last_cycle,
                       const std::atomic<bool>* stop,
                       const std::function<bool(const EngineStatus&)>& on_status,
                       std::string& error) {
  while (!last_cycle || next_cycle_ <= *last_cycle) {
    if (!clock.wait_for_cycle(next_cycle_, stop)) break;
    if (!run_cycle(error)) return false;
    if (on_status && !on_status(status())) break;
    if (stop != nullptr && stop->load()) break;
  }
  return finish(error);
}

EngineStatus Engine::status() {
  // Looking for later numbers scans the folder: do it once per second of run time.
  if (!next_file_absent_) {
    status_.later_present.reset();
  } else {
    const auto per_second = std::max<std::int64_t>(
        1, static_cast<std::int64_t>(std::llround(1.0 / config_.period)));
    if (status_.cycle % per_second == 0) {
      status_.later_present = folder_.next_present_after(next_rpl_);
    }
  }
  return status_;
}

}  // namespace csl::runtime
