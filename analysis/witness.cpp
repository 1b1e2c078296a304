#include "analysis/witness.h"

#include <fmt/format.h>

namespace csl::analysis {

std::string describe(const ir::Net& net, const Component& comp, const Move& move) {
  auto mission = [&](int m) { return net.mission(comp.missions[static_cast<std::size_t>(m)].id).id; };
  switch (move.kind) {
    case MoveKind::Assign: return fmt::format("a task of mission {} is assigned", mission(move.index));
    case MoveKind::Unassign: return fmt::format("a task of mission {} returns to todo", mission(move.index));
    case MoveKind::Complete: return fmt::format("a task of mission {} is done", mission(move.index));
    case MoveKind::Elapse: {
      const ir::InputArcNode& arc = net.input_arc(comp.arcs[static_cast<std::size_t>(move.index)].id);
      if (const auto* signal = std::get_if<ast::SignalCondition>(&arc.condition.test)) {
        return fmt::format("signal '{}' of arc {} is set", signal->name.text, arc.id);
      }
      return fmt::format("the timer of arc {} elapses", arc.id);
    }
    case MoveKind::Fire:
      return fmt::format("{} fires", net.transition(comp.transitions[static_cast<std::size_t>(move.index)].id).id);
  }
  return {};
}

std::string describe(const ir::Net& net, const Component& comp, const std::vector<Move>& moves,
                     std::size_t limit) {
  if (moves.empty()) return "nothing (the initial state)";
  std::string out;
  for (std::size_t i = 0; i < moves.size() && i < limit; ++i) {
    if (i > 0) out += "; ";
    out += describe(net, comp, moves[i]);
  }
  if (moves.size() > limit) out += fmt::format("; ... ({} more)", moves.size() - limit);
  return out;
}

}  // namespace csl::analysis
