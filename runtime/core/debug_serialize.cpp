#include "runtime/core/debug_serialize.h"

#include <algorithm>

#include "ir/ast_dump.h"
#include "ir/state_vocabulary.h"
#include "support/numbers.h"

namespace csl::runtime {
namespace {

std::string num(double v) { return format_number(v); }
std::string opt(const std::optional<double>& v) { return v ? format_number(*v) : "-"; }

std::string condition(const ast::Condition& c) {
  if (const auto* t = std::get_if<ast::TimerCondition>(&c.test)) return "timer=" + num(t->seconds);
  if (const auto* g = std::get_if<ast::SignalCondition>(&c.test)) return "signal=" + g->name.text;
  const auto& s = std::get<ast::StatusCondition>(c.test);
  return "onStatus=" + std::string(ir::to_string(s.status)) + " scope=" + std::string(ir::to_string(s.scope));
}

std::string primitive(const std::optional<ast::Primitive>& p) {
  if (!p) return "composite";
  std::string out = std::string(ir::to_string(p->behavior)) + " dim=" + std::to_string(p->dimension) +
                    " ref=" + p->reference + " radius=" + opt(p->radius) + " width=" + opt(p->width) + " pts=";
  for (const ast::Point& pt : p->points) out += "(" + num(pt.lat) + "," + num(pt.lon) + "," + opt(pt.alt) + ")";
  if (p->at_signal) out += " at_signal=" + p->at_signal->text;
  return out;
}

template <typename List>
std::string ids(const List& list) {
  std::string out = "[";
  for (const auto& id : list) out += std::to_string(id.index) + " ";
  return out + "]";
}

void net_part(const ir::Net& net, std::string& out) {
  out += "seq " + std::to_string(net.next_seq()) + "\nroot T" + ids(net.root().transitions) + " I" +
         ids(net.root().input_arcs) + " O" + ids(net.root().output_arcs) + " M" + ids(net.root().missions) + "\n";
  for (std::size_t i = 0; i < net.mission_count(); ++i) {
    const ir::MissionNode& m = net.mission(ir::MissionId(static_cast<std::int32_t>(i)));
    out += "mission " + std::to_string(i) + " '" + m.id + "' alive=" + std::to_string(m.alive) +
           " name=" + m.name.value_or("-") + " parent=" + std::to_string(m.parent.index) +
           " seq=" + std::to_string(m.added_seq) + " " + primitive(m.primitive) + " T" + ids(m.scope.transitions) +
           " I" + ids(m.scope.input_arcs) + " O" + ids(m.scope.output_arcs) + " M" + ids(m.scope.missions) +
           " in" + ids(m.input_arcs) + " out" + ids(m.output_arcs) + "\n";
  }
  for (std::size_t i = 0; i < net.transition_count(); ++i) {
    const ir::TransitionNode& t = net.transition(ir::TransitionId(static_cast<std::int32_t>(i)));
    out += "transition " + std::to_string(i) + " '" + t.id + "' alive=" + std::to_string(t.alive) +
           " scope=" + std::to_string(t.scope.index) + " seq=" + std::to_string(t.added_seq) +
           " fired=" + opt(t.last_fired) + " in" + ids(t.input_arcs) + " out" + ids(t.output_arcs) + "\n";
  }
  for (std::size_t i = 0; i < net.input_arc_count(); ++i) {
    const ir::InputArcNode& a = net.input_arc(ir::InputArcId(static_cast<std::int32_t>(i)));
    out += "iarc " + std::to_string(i) + " '" + a.id + "' alive=" + std::to_string(a.alive) + " m=" +
           std::to_string(a.mission.index) + " t=" + std::to_string(a.transition.index) + " scope=" +
           std::to_string(a.scope.index) + " seq=" + std::to_string(a.added_seq) + " " + condition(a.condition) +
           " remove=" + std::string(ir::to_string(a.action)) + " written=" + std::to_string(a.action_written) + " clear=" + std::to_string(a.clear_signal) +
           " since=" + num(a.since) + "\n";
  }
  for (std::size_t i = 0; i < net.output_arc_count(); ++i) {
    const ir::OutputArcNode& a = net.output_arc(ir::OutputArcId(static_cast<std::int32_t>(i)));
    out += "oarc " + std::to_string(i) + " '" + a.id + "' alive=" + std::to_string(a.alive) + " t=" +
           std::to_string(a.transition.index) + " m=" + std::to_string(a.mission.index) + " scope=" +
           std::to_string(a.scope.index) + " seq=" + std::to_string(a.added_seq) + "\n";
  }
  // The symbol table, sorted: every live id and what it names.
  std::vector<std::string> symbols;
  for (ir::ElementKind k : {ir::ElementKind::Mission, ir::ElementKind::Transition, ir::ElementKind::InputArc,
                            ir::ElementKind::OutputArc}) {
    for (const std::string& id : net.ids_of(k)) {
      symbols.push_back(id + "=" + std::string(ir::to_string(k)) + ":" + std::to_string(net.find(id)->index));
    }
  }
  std::sort(symbols.begin(), symbols.end());
  out += "symbols";
  for (const std::string& s : symbols) out += " " + s;
  out += "\n";
}

}  // namespace

std::string debug_serialize(const CslState& state) {
  std::string out;
  net_part(state.net(), out);
  for (std::size_t i = 0; i < state.task_count(); ++i) {
    TaskId id(static_cast<std::int32_t>(i));
    const TaskEntry& t = state.task(id);
    out += "task " + std::to_string(i) + " '" + t.id + "' m=" + std::to_string(t.mission.index) + "/" +
           t.mission_id + " created=" + num(t.creation_time) + " " + std::string(ir::to_string(t.status)) +
           "@" + num(t.status_time) + " agent=" + t.agent + " step=" + std::to_string(t.step) +
           " cost=" + num(t.cost) + " token=" + std::to_string(t.token) + " change=" +
           std::to_string(t.last_change) + " lookup=" + std::to_string(state.find_task(t.id).index) +
           (t.placed_at ? " at=" + num(t.placed_at->lat) + "," + num(t.placed_at->lon) : std::string()) + "\n";
  }
  for (std::size_t m = 0; m < state.net().mission_count(); ++m) {
    MissionId mid(static_cast<std::int32_t>(m));
    const MissionTokens& tokens = state.tokens(mid);
    out += "tokens " + std::to_string(m) + " total=" + std::to_string(tokens.total);
    for (const auto& set : tokens.by_status) {
      out += " {";
      for (std::int32_t t : set) out += std::to_string(t) + " ";
      out += "}";
    }
    out += " tasks" + ids(state.tasks_of(mid)) + "\n";
  }
  out += "token_count " + std::to_string(state.token_count()) + "\nchanges" + ids(state.change_log()) +
         "\nfresh " + std::to_string(state.fresh_counter()) + "\nrr " + std::to_string(state.round_robin_start()) +
         "\nresources " + state.resources().agent_id + "@" + num(state.resources().send_time);
  for (const ir::ResourceRecord& r : state.resources().resources) {
    out += " " + r.agent_id + ":" + r.task_id.value_or("-") + ":" + std::string(ir::to_string(r.status)) +
           ":" + num(r.lat) + "," + num(r.lon) + "," + num(r.alt);
  }
  out += "\n";
  for (const auto& [name, s] : state.signals()) {
    out += "signal " + name + " set=" + std::to_string(s.set) + " point=" +
           (s.point ? num(s.point->lat) + "," + num(s.point->lon) : std::string("-")) + " source=" + s.source +
           " time=" + num(s.time) + "\n";
  }
  return out;
}

}  // namespace csl::runtime
