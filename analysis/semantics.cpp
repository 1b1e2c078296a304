#include "analysis/semantics.h"

#include <bit>
#include <limits>

namespace csl::analysis {
namespace {

constexpr int kTodo = status_index(ir::TaskStatus::Todo);
constexpr int kAssigned = status_index(ir::TaskStatus::Assigned);
constexpr int kDone = status_index(ir::TaskStatus::Done);
constexpr int kCancelled = status_index(ir::TaskStatus::Cancelled);

constexpr unsigned bit(int status) { return 1U << static_cast<unsigned>(status); }

// Consumes recorded choices, records new ones (as 0) with their arity.
class Chooser {
 public:
  Chooser(std::vector<std::uint8_t>& choices, std::vector<std::uint8_t>* arity)
      : choices_(choices), arity_(arity) {}
  int choose(int n) {
    if (n <= 1) return 0;
    if (pos_ < choices_.size()) {
      int c = choices_[pos_++];
      return c < n ? c : n - 1;
    }
    choices_.push_back(0);
    if (arity_ != nullptr) arity_->push_back(static_cast<std::uint8_t>(n));
    ++pos_;
    return 0;
  }

 private:
  std::vector<std::uint8_t>& choices_;
  std::vector<std::uint8_t>* arity_;
  std::size_t pos_ = 0;
};

// Whether the status counts of one mission can, by environment moves alone, satisfy every
// condition: req_task (some tokened task has each status) and req_mission (all tokened
// tasks have the status, and there is one).
bool satisfiable(std::uint32_t todo, std::uint32_t assigned, std::uint32_t done,
                 std::uint32_t cancelled, bool track, unsigned req_task, unsigned req_mission) {
  const std::uint64_t open = std::uint64_t{todo} + assigned;
  if (req_mission != 0) {
    if (std::popcount(req_mission) > 1) return false;
    if ((req_task & ~req_mission) != 0) return false;
    if (req_mission == bit(kCancelled)) return open == 0 && done == 0 && cancelled > 0;
    if (req_mission == bit(kDone)) {
      return cancelled == 0 && (track ? (open == 0 && done > 0) : (open + done > 0));
    }
    return done == 0 && cancelled == 0 && open > 0;  // todo or assigned
  }
  if ((req_task & bit(kCancelled)) != 0 && cancelled == 0) return false;
  std::uint64_t need = ((req_task & bit(kTodo)) != 0 ? 1U : 0U) + ((req_task & bit(kAssigned)) != 0 ? 1U : 0U);
  if ((req_task & bit(kDone)) != 0 && done == 0) {
    if (track) return false;
    ++need;
  }
  return open >= need;
}

}  // namespace

Semantics::Semantics(const Component& component, bool capped, std::uint32_t bound)
    : comp_(component),
      capped_(capped),
      bound_(bound < 1 ? 1 : bound),
      omega_(capped ? (bound < 1 ? 2 : bound + 1) : std::numeric_limits<std::uint32_t>::max()) {
  for (const ModelArc& arc : comp_.arcs) {
    if (!arc.timer && (arc.status == ir::TaskStatus::Todo || arc.status == ir::TaskStatus::Assigned)) {
      merge_open_ = false;
    }
  }
}

std::vector<std::uint32_t> Semantics::initial() const {
  std::vector<std::uint32_t> s = comp_.initial;
  if (merge_open_) {
    for (std::size_t m = 0; m < comp_.missions.size(); ++m) {
      s[m * kStatusCount + kTodo] += s[m * kStatusCount + kAssigned];
      s[m * kStatusCount + kAssigned] = 0;
    }
  }
  if (capped_) {
    for (std::size_t i = 0; i < comp_.missions.size() * kStatusCount; ++i) {
      if (s[i] > omega_) s[i] = omega_;
    }
  }
  return s;
}

std::uint32_t Semantics::total(State s, int mission) const {
  std::size_t base = static_cast<std::size_t>(mission * kStatusCount);
  std::uint64_t sum = std::uint64_t{s[base]} + s[base + 1] + s[base + 2] + s[base + 3];
  return sum > omega_ ? omega_ : static_cast<std::uint32_t>(sum);
}

bool Semantics::holds(State s, const ModelArc& arc) const {
  if (arc.timer) return s[comp_.missions.size() * kStatusCount + static_cast<std::size_t>(arc.timer_slot)] != 0;
  std::uint32_t have = count(s, arc.mission, arc.status);
  if (arc.scope == ir::Scope::Task) return have > 0;
  if (have == 0) return false;
  for (int st = 0; st < kStatusCount; ++st) {
    if (st != status_index(arc.status) && count(s, arc.mission, static_cast<ir::TaskStatus>(st)) != 0) return false;
  }
  return true;
}

bool Semantics::enabled(State s, int transition) const {
  const ModelTransition& t = comp_.transitions[static_cast<std::size_t>(transition)];
  if (t.input_arcs.empty()) return false;
  for (int a : t.input_arcs) {
    if (!holds(s, comp_.arcs[static_cast<std::size_t>(a)])) return false;
  }
  return true;
}

bool Semantics::can_be_enabled(State s, int transition) const {
  const ModelTransition& t = comp_.transitions[static_cast<std::size_t>(transition)];
  if (t.input_arcs.empty()) return false;
  for (std::size_t i = 0; i < t.input_arcs.size(); ++i) {
    const ModelArc& arc = comp_.arcs[static_cast<std::size_t>(t.input_arcs[i])];
    if (arc.timer) continue;
    // Gather every status arc of this transition on the same mission (first one only).
    bool first = true;
    unsigned req_task = 0;
    unsigned req_mission = 0;
    for (std::size_t j = 0; j < t.input_arcs.size(); ++j) {
      const ModelArc& other = comp_.arcs[static_cast<std::size_t>(t.input_arcs[j])];
      if (other.timer || other.mission != arc.mission) continue;
      if (j < i) first = false;
      (other.scope == ir::Scope::Task ? req_task : req_mission) |= bit(status_index(other.status));
    }
    if (!first) continue;
    const int m = arc.mission;
    if (!satisfiable(count(s, m, ir::TaskStatus::Todo), count(s, m, ir::TaskStatus::Assigned),
                     count(s, m, ir::TaskStatus::Done), count(s, m, ir::TaskStatus::Cancelled),
                     comp_.missions[static_cast<std::size_t>(m)].track, req_task, req_mission)) {
      return false;
    }
  }
  return true;
}

bool Semantics::stuck(State s) const {
  bool waiting = false;
  for (std::size_t m = 0; m < comp_.missions.size() && !waiting; ++m) {
    waiting = !comp_.missions[m].input_arcs.empty() && total(s, static_cast<int>(m)) > 0;
  }
  if (!waiting) return false;
  for (std::size_t t = 0; t < comp_.transitions.size(); ++t) {
    if (can_be_enabled(s, static_cast<int>(t))) return false;
  }
  return true;
}

bool Semantics::apply(State s, Move& move, std::vector<std::uint32_t>& out,
                      std::vector<std::uint8_t>* arity, std::vector<int>* removed) const {
  // Guards first: most moves of a wide component are not possible, and copying the
  // marking for each of them would make a search step quadratic.
  switch (move.kind) {
    case MoveKind::Assign:
      if (merge_open_ || count(s, move.index, ir::TaskStatus::Todo) == 0) return false;
      break;
    case MoveKind::Unassign:
      if (merge_open_ || count(s, move.index, ir::TaskStatus::Assigned) == 0) return false;
      break;
    case MoveKind::Complete:
      if (comp_.missions[static_cast<std::size_t>(move.index)].track ||
          s[static_cast<std::size_t>(move.index * kStatusCount + (merge_open_ ? kTodo : kAssigned))] == 0) {
        return false;
      }
      break;
    case MoveKind::Elapse: {
      const ModelArc& arc = comp_.arcs[static_cast<std::size_t>(move.index)];
      if (!arc.timer || s[comp_.missions.size() * kStatusCount + static_cast<std::size_t>(arc.timer_slot)] != 0) {
        return false;
      }
      break;
    }
    case MoveKind::Fire:
      if (!enabled(s, move.index)) return false;
      break;
  }
  Chooser chooser(move.choices, arity);
  out.assign(s.begin(), s.end());
  auto at = [&](int m, int st) -> std::uint32_t& { return out[static_cast<std::size_t>(m * kStatusCount + st)]; };
  auto inc = [&](std::uint32_t& x) { x = (x >= omega_) ? omega_ : x + 1; };
  auto dec = [&](std::uint32_t& x) {
    if (capped_ && x == omega_) {
      if (chooser.choose(2) == 1) x = bound_;
    } else {
      --x;
    }
  };
  if (removed != nullptr) removed->clear();
  switch (move.kind) {
    case MoveKind::Assign:
      if (merge_open_ || at(move.index, kTodo) == 0) return false;
      dec(at(move.index, kTodo));
      inc(at(move.index, kAssigned));
      return true;
    case MoveKind::Unassign:
      if (merge_open_ || at(move.index, kAssigned) == 0) return false;
      dec(at(move.index, kAssigned));
      inc(at(move.index, kTodo));
      return true;
    case MoveKind::Complete: {
      const int from = merge_open_ ? kTodo : kAssigned;
      if (comp_.missions[static_cast<std::size_t>(move.index)].track || at(move.index, from) == 0) return false;
      dec(at(move.index, from));
      inc(at(move.index, kDone));
      return true;
    }
    case MoveKind::Elapse: {
      const ModelArc& arc = comp_.arcs[static_cast<std::size_t>(move.index)];
      std::uint32_t& tm = out[comp_.missions.size() * kStatusCount + static_cast<std::size_t>(arc.timer_slot)];
      if (!arc.timer || tm != 0) return false;
      tm = 1;
      return true;
    }
    case MoveKind::Fire: break;
  }
  if (!enabled(s, move.index)) return false;
  const ModelTransition& t = comp_.transitions[static_cast<std::size_t>(move.index)];
  for (int a : t.input_arcs) {
    const ModelArc& arc = comp_.arcs[static_cast<std::size_t>(a)];
    const int m = arc.mission;
    bool took = false;
    if (arc.action == ir::RemoveAction::All) {
      for (int st = 0; st < kStatusCount; ++st) {
        took = took || at(m, st) != 0;
        at(m, st) = 0;
      }
    } else if (!arc.timer && at(m, status_index(arc.status)) != 0) {
      dec(at(m, status_index(arc.status)));
      took = true;
    } else {
      // The oldest tokened task, whose status the counts do not know: any non-empty one.
      int options[kStatusCount];
      int n = 0;
      for (int st = 0; st < kStatusCount; ++st) {
        if (at(m, st) != 0) options[n++] = st;
      }
      if (n > 0) {
        dec(at(m, options[chooser.choose(n)]));
        took = true;
      }
    }
    if (took && removed != nullptr) removed->push_back(a);
  }
  for (int a : t.input_arcs) {
    const ModelArc& arc = comp_.arcs[static_cast<std::size_t>(a)];
    if (arc.timer) out[comp_.missions.size() * kStatusCount + static_cast<std::size_t>(arc.timer_slot)] = 0;
  }
  for (int m : t.output_missions) inc(at(m, kTodo));
  return true;
}

void Semantics::successors(State s, const std::function<void(const Move&, const std::vector<std::uint32_t>&,
                                                             const std::vector<int>&)>& visit) const {
  std::vector<std::uint32_t> next;
  std::vector<int> removed;
  auto all_choices = [&](MoveKind kind, int index) {
    Move move{kind, index, {}};
    std::vector<std::uint8_t> arity;
    while (true) {
      move.choices.resize(arity.size());
      if (!apply(s, move, next, &arity, &removed)) return;
      visit(move, next, removed);
      // Next choice vector (odometer over the recorded arities).
      std::size_t i = arity.size();
      while (i > 0 && move.choices[i - 1] + 1 >= arity[i - 1]) --i;
      if (i == 0) return;
      ++move.choices[i - 1];
      move.choices.resize(i);
      arity.resize(i);
    }
  };
  for (std::size_t m = 0; m < comp_.missions.size(); ++m) {
    const int mi = static_cast<int>(m);
    if (!merge_open_) {
      all_choices(MoveKind::Assign, mi);
      all_choices(MoveKind::Unassign, mi);
    }
    all_choices(MoveKind::Complete, mi);
  }
  for (std::size_t a = 0; a < comp_.arcs.size(); ++a) {
    if (comp_.arcs[a].timer) all_choices(MoveKind::Elapse, static_cast<int>(a));
  }
  for (std::size_t t = 0; t < comp_.transitions.size(); ++t) all_choices(MoveKind::Fire, static_cast<int>(t));
}

}  // namespace csl::analysis
