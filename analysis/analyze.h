#pragma once
// The analysis of a controller (docs/ANALYSIS.md): dead transitions, missions that never
// receive a token, reachable deadlocks, unbounded token growth, conflicts, conditions
// that never hold, timers shorter than the Publisher period, arcs that never remove
// anything. Per component: an exact explicit-state search when the reachable state space
// is finite and fits the budget; else a complete search of the bounded (capped counter)
// over-approximation; else the structural over-approximation. "Can never" claims are
// sound in all three; findings that may be spurious are marked approximate.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/model.h"
#include "ir/net.h"
#include "support/diagnostics.h"

namespace csl::runtime {
class CslState;
}

namespace csl::analysis {

// How a component was analysed, from most to least precise.
enum class Precision { Exact, Bounded, Structural };
std::string_view to_string(Precision p);  // "exact" "bounded" "structural"

struct AnalysisOptions {
  double period = 0.25;             // the Publisher period, seconds
  std::uint32_t bound = 3;          // bounded search: counters 0..bound exact, then "many"
  std::size_t state_budget = 20000; // per component and per search
  bool skip_exact = false;          // go straight to the bounded search (Promela cross-check)
  // When not both empty: analyse only the components containing these.
  std::vector<ir::MissionId> focus_missions;
  std::vector<ir::TransitionId> focus_transitions;
};

struct Finding {
  std::string code;
  Severity severity = Severity::Warning;
  Location location;
  std::string element;  // the id of the element it is about
  std::string message;
  std::vector<DiagnosticNote> notes;
  bool approximate = false;  // may be spurious (found in an over-approximation)
};

struct AnalysisResult {
  std::vector<Finding> findings;  // component order, then a fixed order of checks
  std::size_t components = 0;
  std::size_t exact = 0, bounded = 0, structural = 0;  // components by precision
  std::size_t states = 0;                               // explored, all searches
  [[nodiscard]] bool all_exact() const { return exact == components; }
  // Element ids of the findings with this code.
  [[nodiscard]] std::vector<std::string> elements(std::string_view code) const;
};

AnalysisResult analyze(const ir::Net& net, const Marking& marking, const AnalysisOptions& options);
AnalysisResult analyze(const runtime::CslState& state, const AnalysisOptions& options);

// Reports every finding (strict: warnings become errors; notes stay notes).
void report(const AnalysisResult& result, Diagnostics& diagnostics, bool strict = false);
void report(const Finding& finding, Diagnostics& diagnostics, bool strict = false);

}  // namespace csl::analysis
