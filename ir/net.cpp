#include "ir/net.h"

#include <algorithm>
#include <cassert>
#include <utility>

namespace csl::ir {

MissionId Net::add_mission(MissionId parent, std::string id, std::optional<std::string> name,
                           std::optional<ast::Primitive> primitive, Location location) {
  MissionId mid(static_cast<std::int32_t>(missions_.size()));
  MissionNode node;
  node.id = std::move(id);
  node.name = std::move(name);
  node.parent = parent;
  node.primitive = std::move(primitive);
  node.location = location;
  node.added_seq = next_seq_++;
  symbols_[node.id] = ElementRef{ElementKind::Mission, mid.index};
  missions_.push_back(std::move(node));
  scope_of(parent).missions.push_back(mid);
  return mid;
}

TransitionId Net::add_transition(MissionId scope, std::string id, Location location) {
  TransitionId tid(static_cast<std::int32_t>(transitions_.size()));
  TransitionNode node;
  node.id = std::move(id);
  node.scope = scope;
  node.location = location;
  node.added_seq = next_seq_++;
  symbols_[node.id] = ElementRef{ElementKind::Transition, tid.index};
  transitions_.push_back(std::move(node));
  scope_of(scope).transitions.push_back(tid);
  return tid;
}

InputArcId Net::add_input_arc(MissionId scope, std::string id, MissionId mission,
                              TransitionId transition, ast::Condition condition,
                              RemoveAction action, bool action_written, Location location,
                              double since, bool clear_signal) {
  InputArcId aid(static_cast<std::int32_t>(input_arcs_.size()));
  InputArcNode node;
  node.id = std::move(id);
  node.mission = mission;
  node.transition = transition;
  node.scope = scope;
  node.condition = std::move(condition);
  node.action = action;
  node.action_written = action_written;
  node.clear_signal = clear_signal;
  node.since = since;
  node.location = location;
  node.added_seq = next_seq_++;
  symbols_[node.id] = ElementRef{ElementKind::InputArc, aid.index};
  input_arcs_.push_back(std::move(node));
  scope_of(scope).input_arcs.push_back(aid);
  missions_[mission.slot()].input_arcs.push_back(aid);
  transitions_[transition.slot()].input_arcs.push_back(aid);
  return aid;
}

OutputArcId Net::add_output_arc(MissionId scope, std::string id, TransitionId transition,
                                MissionId mission, Location location) {
  OutputArcId aid(static_cast<std::int32_t>(output_arcs_.size()));
  OutputArcNode node;
  node.id = std::move(id);
  node.transition = transition;
  node.mission = mission;
  node.scope = scope;
  node.location = location;
  node.added_seq = next_seq_++;
  symbols_[node.id] = ElementRef{ElementKind::OutputArc, aid.index};
  output_arcs_.push_back(std::move(node));
  scope_of(scope).output_arcs.push_back(aid);
  missions_[mission.slot()].output_arcs.push_back(aid);
  transitions_[transition.slot()].output_arcs.push_back(aid);
  return aid;
}

namespace {
template <typename T>
void grow(std::vector<T>& v, std::size_t more) {
  if (v.capacity() - v.size() < more) v.reserve(std::max(v.size() + more, 2 * v.capacity()));
}
}  // namespace

void Net::reserve(std::size_t missions, std::size_t transitions, std::size_t input_arcs,
                  std::size_t output_arcs) {
  grow(missions_, missions);
  grow(transitions_, transitions);
  grow(input_arcs_, input_arcs);
  grow(output_arcs_, output_arcs);
  std::size_t symbols = symbols_.size() + missions + transitions + input_arcs + output_arcs;
  if (static_cast<double>(symbols) > static_cast<double>(symbols_.bucket_count()) * symbols_.max_load_factor()) {
    symbols_.reserve(std::max(symbols, 2 * symbols_.size()));
  }
}

namespace {
template <typename T, typename Id>
void pop_if_last(std::vector<T>& list, Id id) {
  assert(!list.empty() && list.back() == id);
  if (!list.empty() && list.back() == id) list.pop_back();
}
}  // namespace

void Net::unadd_last(ElementKind kind) {
  --next_seq_;
  switch (kind) {
    case ElementKind::Mission: {
      MissionId id(static_cast<std::int32_t>(missions_.size() - 1));
      MissionNode& node = missions_.back();
      pop_if_last(scope_of(node.parent).missions, id);
      symbols_.erase(node.id);
      missions_.pop_back();
      return;
    }
    case ElementKind::Transition: {
      TransitionId id(static_cast<std::int32_t>(transitions_.size() - 1));
      TransitionNode& node = transitions_.back();
      pop_if_last(scope_of(node.scope).transitions, id);
      symbols_.erase(node.id);
      transitions_.pop_back();
      return;
    }
    case ElementKind::InputArc: {
      InputArcId id(static_cast<std::int32_t>(input_arcs_.size() - 1));
      InputArcNode& node = input_arcs_.back();
      pop_if_last(scope_of(node.scope).input_arcs, id);
      pop_if_last(missions_[node.mission.slot()].input_arcs, id);
      pop_if_last(transitions_[node.transition.slot()].input_arcs, id);
      symbols_.erase(node.id);
      input_arcs_.pop_back();
      return;
    }
    case ElementKind::OutputArc: {
      OutputArcId id(static_cast<std::int32_t>(output_arcs_.size() - 1));
      OutputArcNode& node = output_arcs_.back();
      pop_if_last(scope_of(node.scope).output_arcs, id);
      pop_if_last(missions_[node.mission.slot()].output_arcs, id);
      pop_if_last(transitions_[node.transition.slot()].output_arcs, id);
      symbols_.erase(node.id);
      output_arcs_.pop_back();
      return;
    }
    case ElementKind::Token:
    case ElementKind::Task:
      ++next_seq_;  // not Net entities
      return;
  }
}

ast::Primitive Net::replace_primitive(MissionId mission, ast::Primitive primitive) {
  ast::Primitive old = std::move(*missions_[mission.slot()].primitive);
  missions_[mission.slot()].primitive = std::move(primitive);
  return old;
}

Net::ArcRule Net::replace_arc_condition(InputArcId arc, ArcRule rule) {
  InputArcNode& node = input_arcs_[arc.slot()];
  ArcRule old{std::move(node.condition), node.action, node.action_written, node.since,
              node.clear_signal};
  node.condition = std::move(rule.condition);
  node.action = rule.action;
  node.action_written = rule.action_written;
  node.clear_signal = rule.clear_signal;
  node.since = rule.since;
  return old;
}

std::optional<std::string> Net::rename_mission(MissionId mission, std::optional<std::string> name) {
  std::optional<std::string> old = std::move(missions_[mission.slot()].name);
  missions_[mission.slot()].name = std::move(name);
  return old;
}

std::optional<ElementRef> Net::find(std::string_view id) const {
  auto it = symbols_.find(id);
  if (it == symbols_.end()) return std::nullopt;
  return it->second;
}

MissionId Net::find_mission(std::string_view id) const {
  auto ref = find(id);
  return ref && ref->kind == ElementKind::Mission ? ref->mission() : MissionId::none();
}
TransitionId Net::find_transition(std::string_view id) const {
  auto ref = find(id);
  return ref && ref->kind == ElementKind::Transition ? ref->transition() : TransitionId::none();
}
InputArcId Net::find_input_arc(std::string_view id) const {
  auto ref = find(id);
  return ref && ref->kind == ElementKind::InputArc ? ref->input_arc() : InputArcId::none();
}
OutputArcId Net::find_output_arc(std::string_view id) const {
  auto ref = find(id);
  return ref && ref->kind == ElementKind::OutputArc ? ref->output_arc() : OutputArcId::none();
}

std::vector<std::string> Net::ids_of(ElementKind kind) const {
  std::vector<std::string> out;
  for (const auto& [id, ref] : symbols_) {
    if (ref.kind == kind) out.push_back(id);
  }
  std::sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) {
    return natural_less(a, b);
  });
  return out;
}

bool natural_less(std::string_view a, std::string_view b) {
  std::size_t i = 0;
  std::size_t j = 0;
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      std::size_t ei = i;
      std::size_t ej = j;
      while (ei < a.size() && digit(a[ei])) ++ei;
      while (ej < b.size() && digit(b[ej])) ++ej;
      std::string_view na = a.substr(i, ei - i);
      std::string_view nb = b.substr(j, ej - j);
      while (na.size() > 1 && na.front() == '0') na.remove_prefix(1);
      while (nb.size() > 1 && nb.front() == '0') nb.remove_prefix(1);
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      i = ei;
      j = ej;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  if ((a.size() - i) != (b.size() - j)) return (a.size() - i) < (b.size() - j);
  return a < b;  // equal under the natural order (e.g. "01" vs "1"): fall back to bytes
}

std::size_t mission_depth(const Net& net, MissionId mission) {
  std::size_t depth = 0;
  for (MissionId m = mission; m.valid(); m = net.mission(m).parent) ++depth;
  return depth;
}

}  // namespace csl::ir
