// Net::remove and Net::revive: deletion leaves tombstones, so revive is exact.
#include "ir/net.h"

namespace csl::ir {

Removed Net::remove(ElementRef element) {
  Removed out;
  switch (element.kind) {
    case ElementKind::Mission: remove_mission_tree(element.mission(), out); break;
    case ElementKind::Transition: remove_transition(element.transition(), out); break;
    case ElementKind::InputArc: remove_input_arc(element.input_arc(), out); break;
    case ElementKind::OutputArc: remove_output_arc(element.output_arc(), out); break;
    case ElementKind::Token:
    case ElementKind::Task: break;
  }
  return out;
}

void Net::remove_input_arc(InputArcId id, Removed& out) {
  InputArcNode& node = input_arcs_[id.slot()];
  if (!node.alive) return;
  node.alive = false;
  symbols_.erase(node.id);
  out.input_arcs.push_back(id);
}

void Net::remove_output_arc(OutputArcId id, Removed& out) {
  OutputArcNode& node = output_arcs_[id.slot()];
  if (!node.alive) return;
  node.alive = false;
  symbols_.erase(node.id);
  out.output_arcs.push_back(id);
}

void Net::remove_transition(TransitionId id, Removed& out) {
  TransitionNode& node = transitions_[id.slot()];
  if (!node.alive) return;
  for (InputArcId arc : node.input_arcs) remove_input_arc(arc, out);
  for (OutputArcId arc : node.output_arcs) remove_output_arc(arc, out);
  node.alive = false;
  symbols_.erase(node.id);
  out.transitions.push_back(id);
}

void Net::remove_mission_tree(MissionId id, Removed& out) {
  MissionNode& node = missions_[id.slot()];
  if (!node.alive) return;
  // Removal never grows a store, so `node` stays valid across the recursion.
  for (InputArcId arc : node.scope.input_arcs) remove_input_arc(arc, out);
  for (OutputArcId arc : node.scope.output_arcs) remove_output_arc(arc, out);
  for (TransitionId t : node.scope.transitions) remove_transition(t, out);
  for (MissionId child : node.scope.missions) remove_mission_tree(child, out);
  for (InputArcId arc : node.input_arcs) remove_input_arc(arc, out);
  for (OutputArcId arc : node.output_arcs) remove_output_arc(arc, out);
  node.alive = false;
  symbols_.erase(node.id);
  out.missions.push_back(id);
}

void Net::revive(const Removed& removed) {
  for (MissionId id : removed.missions) {
    missions_[id.slot()].alive = true;
    symbols_[missions_[id.slot()].id] = ElementRef{ElementKind::Mission, id.index};
  }
  for (TransitionId id : removed.transitions) {
    transitions_[id.slot()].alive = true;
    symbols_[transitions_[id.slot()].id] = ElementRef{ElementKind::Transition, id.index};
  }
  for (InputArcId id : removed.input_arcs) {
    input_arcs_[id.slot()].alive = true;
    symbols_[input_arcs_[id.slot()].id] = ElementRef{ElementKind::InputArc, id.index};
  }
  for (OutputArcId id : removed.output_arcs) {
    output_arcs_[id.slot()].alive = true;
    symbols_[output_arcs_[id.slot()].id] = ElementRef{ElementKind::OutputArc, id.index};
  }
}

}  // namespace csl::ir
