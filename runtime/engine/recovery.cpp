#include "runtime/engine/recovery.h"

#include <fmt/format.h>


#include "runtime/core/ccs.h"
#include "runtime/core/firing.h"
#include "runtime/core/export.h"
#include "runtime/core/patch.h"
#include "runtime/engine/clock.h"
#include "runtime/engine/document_source.h"
#include "runtime/engine/report_codec.h"
#include "support/diagnostic_printer.h"
#include "support/numbers.h"

namespace csl::runtime {
std::optional<CslState> load_initial(SourceManager& sources, const JournalSetup& setup,
                                     Diagnostics& diags, const frontend::ReadOptions& limits) {
  if (setup.initial_name.empty()) return CslState::null_controller(limits.max_depth);
  auto document = parse_mcl(sources, setup.initial_name, setup.initial_text, diags, limits);
  if (!document) return std::nullopt;
  return CslState::load(*document, 0.0, diags, limits.max_depth);
}

namespace {

bool empty_report(const CcsReport& report) {
  return report.task_updates.empty() && !report.resources;
}

// Cycle after cycle, the port is published and collected as the live run did it.
class PortReplayer {
 public:
  PortReplayer(PortReplay& replay, const CslState& state, RecoveryStats& stats)
      : replay_(replay), state_(state), stats_(stats) {}

  // Runs the port's cycles before `cycle`; none of them had a report.
  bool run_before(std::int64_t cycle, std::string& error) {
    while (next_ < cycle) {
      if (!run_one(nullptr, error)) return false;
    }
    return true;
  }
  // Runs the port's cycle `cycle` (all before it first), whose journaled report is `journaled`.
  bool run_with(std::int64_t cycle, const CcsReport& journaled, std::string& error) {
    return run_before(cycle, error) && run_one(&journaled, error);
  }

 private:
  bool run_one(const CcsReport* journaled, std::string& error) {
    const std::int64_t k = next_++;
    const double now = cycle_time(k, replay_.period);
    replay_.port.publish(k == 0 ? task_state(state_, now)
                                : task_state_since(state_, replay_.mark, now));
    replay_.mark = state_.change_mark();
    CcsReport report = replay_.port.collect();
    drop_non_finite_records(report);
    ++stats_.port_cycles;
    const bool same =
        journaled == nullptr
            ? empty_report(report)
            : !empty_report(report) && encode_report(report) == encode_report(*journaled);
    if (same) return true;
    error = fmt::format(
        "recovery: the CCS, replayed, reported {} in cycle {} ({} s) where the journal has {}: "
        "it cannot resume this run (was it started with other options?)",
        empty_report(report) ? "nothing" : "another report", k, format_number(now),
        journaled == nullptr ? "nothing" : "another report");
    return false;
  }

  PortReplay& replay_;
  const CslState& state_;
  RecoveryStats& stats_;
  std::int64_t next_ = 0;
};

}  // namespace

bool replay_journal(Journal& journal, CslState& state, SourceManager& sources,
                    const RplFolder& folder, RecoveryStats& stats, std::string& error,
                    PortReplay* port) {
  std::optional<PortReplayer> replayer;
  if (port != nullptr) replayer.emplace(*port, state, stats);
  auto step = [&](const ReplayStep& s) {
    // The port's cycles run at their place in the cycle: after its signals, patch and
    // firings, before its report is applied.
    if (replayer && s.kind != ReplayStep::Kind::Report && !replayer->run_before(s.cycle, error)) {
      return false;
    }
    switch (s.kind) {
      case ReplayStep::Kind::Patch: {
        // The live run named each file by its path in the folder; so does the replay.
        std::string name = folder.path_of(s.number);
        if (!s.applied) {
          sources.add(std::move(name), s.text);  // keeps later source ids aligned
          return true;
        }
        Diagnostics diags;
        auto program = parse_rpl(sources, std::move(name), s.text, diags, state.net().max_depth());
        if (!program) {
          error = fmt::format("recovery: {} (applied in cycle {}) no longer parses:\n{}", s.file,
                              s.cycle, diagnostics_text(sources, diags));
          return false;
        }
        PatchResult result = apply_patch(state, *program, s.time);
        if (!result.applied) {
          error = fmt::format("recovery: {} (applied in cycle {}) no longer applies", s.file,
                              s.cycle);
          return false;
        }
        ++stats.patches;
        return true;
      }
      case ReplayStep::Kind::Firings: {
        auto firings = fire(state, s.time, static_cast<int>(s.transitions.size()));
        bool same = firings.size() == s.transitions.size();
        for (std::size_t i = 0; same && i < firings.size(); ++i) {
          same = firings[i].transition_id == s.transitions[i];
        }
        if (!same) {
          error = fmt::format("recovery: the firings of cycle {} differ from the journal's",
                              s.cycle);
          return false;
        }
        stats.firings += static_cast<std::int64_t>(firings.size());
        return true;
      }
      case ReplayStep::Kind::Signal:
        apply_signal(state, s.signal, s.time);
        ++stats.signals;
        return true;
      case ReplayStep::Kind::Report:
        if (replayer && !replayer->run_with(s.cycle, s.report, error)) return false;
        apply_ccs_report(state, s.report, s.time);
        ++stats.reports;
        return true;
    }
    return false;
  };
  if (!journal.replay(step, error)) return false;
  // The cycles after the last journaled step (idle ones, whose progress was committed).
  return !replayer || replayer->run_before(port->cycles, error);
}

}  // namespace csl::runtime
