#pragma once
// Explicit-state search of one component's abstract model (breadth first, so witnesses
// are shortest), within a state budget. Exact counters: every state found is reachable
// in the model; the search is complete only when the reachable set is finite and fits
// the budget, and it looks for pumpable cycles (unbounded growth). Capped counters: the
// state space is finite, a complete search over-approximates every reachable state.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "analysis/semantics.h"

namespace csl::analysis {

struct SearchOptions {
  bool capped = false;
  std::uint32_t bound = 3;        // capped counters: 0..bound exact, then omega
  std::size_t state_budget = 20000;
  std::size_t cell_budget = std::size_t{1} << 24;  // states x counters kept (64 MiB)
  // States x (counters + transitions + arcs): what visiting a state costs, so a dense
  // component (60 transitions each joining 60 missions) is searched in tens of
  // milliseconds, then analysed approximately, instead of taking seconds. Deterministic,
  // unlike a clock: the same controller gets the same findings on every machine.
  std::size_t work_budget = std::size_t{1} << 22;
  std::size_t ancestor_window = 256;  // how far back a new state is compared (pumping)
};

struct Witness {
  std::vector<Move> path;   // from the initial marking
  std::vector<Move> cycle;  // unbounded growth: repeating it grows `missions` forever
  std::vector<int> missions;
};

// One per pair of transitions, however many missions they share: a dense patch (60
// transitions all joined on 60 missions) gives 1,770 findings, not 106,200.
struct Conflict {
  int first = 0;   // transitions (local), first < second
  int second = 0;
  std::vector<int> missions;  // every mission both take tokens from, ascending
  friend bool operator==(const Conflict&, const Conflict&) = default;
};

// Every pair of transitions of the component that take tokens of a common mission, with
// those missions, ordered by (first, second). Depends on the arcs only, not on a state.
std::vector<Conflict> sharing_pairs(const Component& component);

struct SearchResult {
  bool complete = false;     // every reachable state (of this semantics) was visited
  bool saw_omega = false;    // capped: some counter exceeded the bound
  std::size_t states = 0;
  std::vector<char> fired;        // per transition
  std::vector<char> token;        // per mission: holds a token in some state
  std::vector<char> arc_held;     // per arc: its condition holds in some state
  std::vector<char> arc_removed;  // per arc: removed a token in some firing
  std::vector<Conflict> conflicts;
  std::optional<Witness> deadlock;
  std::optional<Witness> unbounded;
};

SearchResult search(const Component& component, const SearchOptions& options);

}  // namespace csl::analysis
