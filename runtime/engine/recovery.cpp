#include "runtime/engine/recovery.h"

#include <fmt/format.h>

#include <sstream>

#include "runtime/core/ccs.h"
#include "runtime/core/firing.h"
#include "runtime/core/patch.h"
#include "runtime/engine/document_source.h"
#include "support/diagnostic_printer.h"

namespace csl::runtime {
std::optional<CslState> load_initial(SourceManager& sources, const JournalSetup& setup,
                                     Diagnostics& diags, const frontend::ReadOptions& limits) {
  if (setup.initial_name.empty()) return CslState::null_controller(limits.max_depth);
  auto document = parse_mcl(sources, setup.initial_name, setup.initial_text, diags, limits);
  if (!document) return std::nullopt;
  return CslState::load(*document, 0.0, diags, limits.max_depth);
}

bool replay_journal(Journal& journal, CslState& state, SourceManager& sources,
                    const RplFolder& folder, RecoveryStats& stats, std::string& error) {
  auto step = [&](const ReplayStep& s) {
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
          std::ostringstream text;
          print_diagnostics(text, sources, diags);
          error = fmt::format("recovery: {} (applied in cycle {}) no longer parses:\n{}", s.file,
                              s.cycle, text.str());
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
        apply_ccs_report(state, s.report, s.time);
        ++stats.reports;
        return true;
    }
    return false;
  };
  return journal.replay(step, error);
}

}  // namespace csl::runtime
