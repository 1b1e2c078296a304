// to_document: the live Net as an MCL document in canonical order.
#include "ir/net.h"

namespace csl::ir {
namespace {

ast::Ref ref(const std::string& text) { return ast::Ref{text, Location{}}; }

void write_scope(const Net& net, const ScopeMembers& scope, std::vector<ast::Element>& out);

ast::Mission write_mission(const Net& net, MissionId id) {
  const MissionNode& node = net.mission(id);
  ast::Mission m;
  m.mid = ast::Ref{node.id, node.location};
  m.name = node.name;
  m.primitive = node.primitive;
  m.location = node.location;
  if (!node.is_primitive()) write_scope(net, node.scope, m.children);
  return m;
}

void write_scope(const Net& net, const ScopeMembers& scope, std::vector<ast::Element>& out) {
  out.reserve(out.size() + scope.transitions.size() + scope.input_arcs.size() +
              scope.output_arcs.size() + scope.missions.size());
  for (TransitionId id : scope.transitions) {
    const TransitionNode& t = net.transition(id);
    if (t.alive) out.push_back(ast::Element{ast::Transition{ast::Ref{t.id, t.location}, t.location}});
  }
  for (InputArcId id : scope.input_arcs) {
    const InputArcNode& a = net.input_arc(id);
    if (!a.alive) continue;
    ast::InputArc arc;
    arc.id = ast::Ref{a.id, a.location};
    arc.mission = ref(net.mission(a.mission).id);
    arc.transition = ref(net.transition(a.transition).id);
    arc.condition = a.condition;
    arc.action = a.action;
    arc.action_written = true;
    arc.clear_signal = a.clear_signal;
    arc.location = a.location;
    out.push_back(ast::Element{std::move(arc)});
  }
  for (OutputArcId id : scope.output_arcs) {
    const OutputArcNode& a = net.output_arc(id);
    if (!a.alive) continue;
    ast::OutputArc arc;
    arc.id = ast::Ref{a.id, a.location};
    arc.transition = ref(net.transition(a.transition).id);
    arc.mission = ref(net.mission(a.mission).id);
    arc.location = a.location;
    out.push_back(ast::Element{std::move(arc)});
  }
  for (MissionId id : scope.missions) {
    if (net.mission(id).alive) out.push_back(ast::Element{write_mission(net, id)});
  }
}

}  // namespace

ast::MclDocument to_document(const Net& net, std::size_t extra_capacity) {
  ast::MclDocument doc;
  const ScopeMembers& root = net.root();
  doc.elements.reserve(root.transitions.size() + root.input_arcs.size() + root.output_arcs.size() +
                       root.missions.size() + extra_capacity);
  write_scope(net, root, doc.elements);
  return doc;
}

}  // namespace csl::ir
