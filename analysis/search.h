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
  std::size_t ancestor_window = 256;  // how far back a new state is compared (pumping)
};

struct Witness {
  std::vector<Move> path;   // from the initial marking
  std::vector<Move> cycle;  // unbounded growth: repeating it grows `missions` forever
  std::vector<int> missions;
};

struct Conflict {
  int first = 0;   // transitions (local), first < second
  int second = 0;
  int mission = 0; // a mission both take tokens from
  friend bool operator==(const Conflict&, const Conflict&) = default;
};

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
