#pragma once
// The moves of the abstract model of one component (docs/ANALYSIS.md, "The model"):
// environment moves (a todo task is assigned, an assigned task returns to todo or is
// done (TRAVEL only), a timer elapses) and firings. Cancellation is not a move: only RPL
// cancels. Counters are exact, or capped: values 0..bound exact and omega = bound + 1
// standing for "more than bound" (omega + 1 = omega; omega - 1 is omega or bound).
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "analysis/model.h"

namespace csl::analysis {

enum class MoveKind { Assign, Unassign, Complete, Elapse, Fire };

struct Move {
  MoveKind kind = MoveKind::Fire;
  int index = 0;                       // mission, timer arc (arc index) or transition
  std::vector<std::uint8_t> choices;   // nondeterministic choices taken, in order
};

using State = std::span<const std::uint32_t>;

class Semantics {
 public:
  // capped: counters saturate at omega = bound + 1.
  Semantics(const Component& component, bool capped, std::uint32_t bound);

  [[nodiscard]] const Component& component() const { return comp_; }
  [[nodiscard]] std::uint32_t omega() const { return omega_; }
  [[nodiscard]] bool capped() const { return capped_; }
  // True when no arc tests todo or assigned: the two are merged (all open tasks count
  // as todo and Assign/Unassign are not generated). Results are unchanged.
  [[nodiscard]] bool merge_open() const { return merge_open_; }

  // The initial marking (capped and canonical for this semantics).
  [[nodiscard]] std::vector<std::uint32_t> initial() const;

  [[nodiscard]] std::uint32_t count(State s, int mission, ir::TaskStatus status) const {
    return s[static_cast<std::size_t>(mission * kStatusCount + status_index(status))];
  }
  [[nodiscard]] std::uint32_t total(State s, int mission) const;
  [[nodiscard]] bool holds(State s, const ModelArc& arc) const;
  [[nodiscard]] bool enabled(State s, int transition) const;
  // Whether environment moves alone (assignments, completions, timers) can enable it.
  [[nodiscard]] bool can_be_enabled(State s, int transition) const;
  // Tokens wait in a mission with input arcs and no transition can ever be enabled.
  [[nodiscard]] bool stuck(State s) const;

  // Applies a move. Choices beyond move.choices are taken as 0 and appended (with their
  // arity in `arity`, when given). removed: arcs that removed at least one token.
  // False when the move's guard does not hold.
  bool apply(State s, Move& move, std::vector<std::uint32_t>& out,
             std::vector<std::uint8_t>* arity = nullptr, std::vector<int>* removed = nullptr) const;

  // Every successor, with the move (and its choices) that leads to it.
  void successors(State s, const std::function<void(const Move&, const std::vector<std::uint32_t>&,
                                                    const std::vector<int>& removed)>& visit) const;

 private:
  const Component& comp_;
  bool capped_;
  std::uint32_t bound_;
  std::uint32_t omega_;
  bool merge_open_ = true;
};

}  // namespace csl::analysis
