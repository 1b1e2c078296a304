#include "analysis/component_analysis.h"

#include "analysis/semantics.h"

namespace csl::analysis {

ComponentAnalysis analyze_component(const Component& comp, const AnalysisOptions& options) {
  ComponentAnalysis out;
  out.plain = structural(comp, false);
  out.with_cancel = structural(comp, true);
  if (comp.transitions.empty()) {
    // Nothing moves tokens: the initial marking is all there is.
    out.precision = Precision::Exact;
    SearchResult trivial;
    trivial.complete = true;
    trivial.states = 1;
    for (std::size_t m = 0; m < comp.missions.size(); ++m) {
      bool any = false;
      for (int s = 0; s < kStatusCount; ++s) any = any || comp.initial[m * kStatusCount + static_cast<std::size_t>(s)] != 0;
      trivial.token.push_back(any ? 1 : 0);
    }
    out.complete = std::move(trivial);
    return out;
  }
  SearchOptions search_options;
  search_options.bound = options.bound;
  search_options.state_budget = options.state_budget;
  if (!options.skip_exact) {
    out.exact_attempted = true;
    SearchResult exact = search(comp, search_options);
    out.states += exact.states;
    out.exact_deadlock = exact.deadlock;
    out.unbounded = exact.unbounded;
    out.exact_conflicts = exact.conflicts;
    if (exact.complete) {
      out.precision = Precision::Exact;
      out.complete = std::move(exact);
      return out;
    }
  }
  search_options.capped = true;
  SearchResult bounded = search(comp, search_options);
  out.states += bounded.states;
  if (bounded.complete) {
    // A bounded search that never exceeded the bound visited exactly the reachable states.
    out.precision = bounded.saw_omega ? Precision::Bounded : Precision::Exact;
    if (out.precision == Precision::Exact) {
      if (!out.exact_deadlock) out.exact_deadlock = bounded.deadlock;
      out.exact_conflicts = bounded.conflicts;
    }
    out.complete = std::move(bounded);
  } else {
    out.precision = Precision::Structural;
  }
  // A deadlock the bounded search found is genuine when its path replays with exact counts.
  if (!out.exact_deadlock && out.complete && out.complete->deadlock) {
    const Semantics exact(comp, false, options.bound);
    std::vector<std::uint32_t> s = exact.initial();
    std::vector<std::uint32_t> next;
    bool ok = true;
    for (Move m : out.complete->deadlock->path) {
      ok = ok && exact.apply(State(s), m, next);
      if (ok) s.swap(next);
    }
    if (ok && exact.stuck(State(s))) out.exact_deadlock = out.complete->deadlock;
  }
  return out;
}

}  // namespace csl::analysis
