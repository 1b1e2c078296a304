#pragma once
// Analysing one component: the searches tried in order of precision, and what each found.
#include <optional>
#include <vector>

#include "analysis/analyze.h"
#include "analysis/model.h"
#include "analysis/search.h"
#include "analysis/structural.h"

namespace csl::analysis {

struct ComponentAnalysis {
  Precision precision = Precision::Structural;
  // The complete search the claims rest on (Exact: exact counters; Bounded: capped).
  std::optional<SearchResult> complete;
  // From the exact search, complete or not: every state it met is reachable in the model,
  // so these are genuine (never approximate).
  std::optional<Witness> exact_deadlock;
  std::optional<Witness> unbounded;
  std::vector<Conflict> exact_conflicts;
  bool exact_attempted = false;
  StructuralResult plain;        // structural, environment as in the model
  StructuralResult with_cancel;  // structural, with RPL cancellations as environment moves
  std::size_t states = 0;
};

ComponentAnalysis analyze_component(const Component& component, const AnalysisOptions& options);

// Appends the findings of one analysed component.
void add_findings(const ir::Net& net, const Component& component, const ComponentAnalysis& analysis,
                  const AnalysisOptions& options, std::vector<Finding>& out);

}  // namespace csl::analysis
