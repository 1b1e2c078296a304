#include "editor/symbol_index.h"

#include <fmt/format.h>

#include <algorithm>
#include <tuple>
#include <type_traits>

#include "support/numbers.h"

namespace csl::editor {
namespace {

bool word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
         c == '+' || c == '-' || static_cast<unsigned char>(c) >= 0x80;
}

std::string primitive_words(const ast::Primitive& p) {
  const bool travel = p.behavior == ir::Behavior::Travel;
  std::string words = travel ? (p.dimension == 2 ? "sweep" : "visit") : (p.dimension == 0 ? "loiter" : "patrol");
  words += p.dimension == 0 ? " point" : p.dimension == 1 ? " line" : " area";
  return words;
}

std::string describe_primitive(const ast::Primitive& p) {
  std::string text = fmt::format("**{}** ({} DIMENSION={})", primitive_words(p),
                                 p.behavior == ir::Behavior::Travel ? "TRAVEL" : "TRACK", p.dimension);
  if (p.at_signal) text += "\n\nat signal " + p.at_signal->text + " (its last point when a task is created)";
  else text += fmt::format("\n\n{} point{}:", p.points.size(), p.points.size() == 1 ? "" : "s");
  for (const ast::Point& pt : p.points) {
    text += fmt::format(" ({}, {}{})", format_number(pt.lat), format_number(pt.lon),
                        pt.alt ? " alt " + format_number(*pt.alt) : std::string());
  }
  if (p.radius) text += "\n\nradius " + format_number(*p.radius) + " m";
  if (p.width) text += "\n\nwidth " + format_number(*p.width) + " m";
  if (p.reference != "INERTIAL") text += "\n\nreference " + p.reference;
  return text;
}

std::string describe_condition(const ast::InputArc& a) {
  std::string when;
  if (const auto* s = std::get_if<ast::StatusCondition>(&a.condition.test)) {
    when = fmt::format("{} scope {}", ir::to_string(s->status), ir::to_string(s->scope));
  } else if (const auto* t = std::get_if<ast::TimerCondition>(&a.condition.test)) {
    when = "timer " + format_number(t->seconds);
  } else {
    when = "signal " + std::get<ast::SignalCondition>(a.condition.test).name.text;
  }
  return fmt::format("when {} remove {}{}", when, ir::to_string(a.action), a.clear_signal ? " clear" : "");
}

}  // namespace

std::pair<std::uint32_t, std::uint32_t> id_extent(std::string_view line, std::uint32_t column) {
  if (column == 0 || column > line.size()) return {column, 0};
  std::size_t i = column - 1;
  auto quoted = [&](std::size_t open) -> std::pair<std::uint32_t, std::uint32_t> {
    const char quote = line[open];
    std::size_t k = open + 1;
    while (k < line.size() && line[k] != quote) k += line[k] == '\\' && quote == '"' && k + 1 < line.size() ? 2 : 1;
    return {static_cast<std::uint32_t>(open + 1), static_cast<std::uint32_t>(std::min(k + 1, line.size()) - open)};
  };
  if (line[i] == '"') return quoted(i);
  std::size_t end = i;
  while (end < line.size() && word_char(line[end])) ++end;
  // An XML attribute: name = "value" (blanks allowed around '='): the value, inside its quotes.
  std::size_t k = end;
  while (k < line.size() && (line[k] == ' ' || line[k] == '\t')) ++k;
  if (k < line.size() && line[k] == '=' && end > i) {
    ++k;
    while (k < line.size() && (line[k] == ' ' || line[k] == '\t')) ++k;
    if (k < line.size() && (line[k] == '"' || line[k] == '\'')) {
      auto [start, length] = quoted(k);
      // the value without its quotes
      return {start + 1, length >= 2 ? length - 2 : 0};
    }
  }
  return {column, static_cast<std::uint32_t>(end - i)};
}

std::size_t SymbolIndex::record(IdSpace space, const ast::Ref& ref, bool declaration) {
  Occurrence o{space, ref.text, ref.location, 0, declaration};
  if (ref.location.known() && ref.location.file.index < static_cast<std::int32_t>(sources_->size())) {
    auto [column, length] = id_extent(sources_->file(ref.location.file).line(ref.location.line), ref.location.column);
    o.location.column = column;
    o.length = length;
  }
  occurrences_.push_back(std::move(o));
  return occurrences_.size() - 1;
}

void SymbolIndex::reference(IdSpace space, const ast::Ref& ref) { record(space, ref, false); }

void SymbolIndex::element(const ast::Element& e, const std::optional<std::string>& parent) {
  const IdSpace space = e.kind() == ir::ElementKind::Token || e.kind() == ir::ElementKind::Task ? IdSpace::Task
                                                                                                  : IdSpace::Element;
  const std::size_t occurrence = record(space, e.id(), true);
  declarations_.push_back({space, e.id().text, e.kind(), &e, occurrence, parent});
  by_id_.try_emplace({space, e.id().text}, declarations_.size() - 1);
  struct Visitor {
    SymbolIndex& index;
    void operator()(const ast::Mission& m) const {
      for (const ast::Element& child : m.children) index.element(child, m.mid.text);
    }
    void operator()(const ast::Transition&) const {}
    void operator()(const ast::InputArc& a) const {
      index.reference(IdSpace::Element, a.mission);
      index.reference(IdSpace::Element, a.transition);
    }
    void operator()(const ast::OutputArc& a) const {
      index.reference(IdSpace::Element, a.transition);
      index.reference(IdSpace::Element, a.mission);
    }
    void operator()(const ast::Token& t) const { index.reference(IdSpace::Element, t.mission); }
    void operator()(const ast::Task& t) const { index.reference(IdSpace::Element, t.mission); }
  };
  std::visit(Visitor{*this}, e.node);
}

void SymbolIndex::add(const ast::Document& document, const SourceManager& sources) {
  sources_ = &sources;
  if (const auto* mcl = std::get_if<ast::MclDocument>(&document.body)) {
    for (const ast::Element& e : mcl->elements) element(e, std::nullopt);
    sort_positions();
    return;
  }
  for (const ast::Command& command : std::get<ast::RplProgram>(document.body).commands) {
    if (const auto* add_command = std::get_if<ast::AddCommand>(&command.action)) {
      if (add_command->parent) reference(IdSpace::Element, *add_command->parent);
      element(add_command->element, add_command->parent ? std::optional(add_command->parent->text) : std::nullopt);
    } else if (const auto* del = std::get_if<ast::DeleteCommand>(&command.action)) {
      const bool task = del->kind && (*del->kind == ir::ElementKind::Token || *del->kind == ir::ElementKind::Task);
      const std::size_t at = record(task ? IdSpace::Task : IdSpace::Element, del->target, false);
      if (!del->kind) untyped_deletes_.push_back(at);
    } else {
      // `update mission 8 = ...`: the id names the element it replaces, a reference.
      const auto& update = std::get<ast::UpdateCommand>(command.action);
      std::visit(
          [&](const auto& node) {
            if constexpr (std::is_same_v<std::decay_t<decltype(node)>, ast::InputArc>) {
              reference(IdSpace::Element, node.id);
              reference(IdSpace::Element, node.mission);
              reference(IdSpace::Element, node.transition);
            } else {
              reference(IdSpace::Element, node.mid);
            }
          },
          update.replacement);
    }
  }
  sort_positions();
  for (std::size_t at : untyped_deletes_) {
    Occurrence& o = occurrences_[at];
    if (!by_id_.contains({IdSpace::Element, o.id}) && by_id_.contains({IdSpace::Task, o.id})) o.space = IdSpace::Task;
  }
}

void SymbolIndex::sort_positions() {
  by_position_.resize(occurrences_.size());
  for (std::size_t i = 0; i < by_position_.size(); ++i) by_position_[i] = i;
  std::stable_sort(by_position_.begin(), by_position_.end(), [this](std::size_t a, std::size_t b) {
    const Location& x = occurrences_[a].location;
    const Location& y = occurrences_[b].location;
    return std::tie(x.file.index, x.line, x.column) < std::tie(y.file.index, y.line, y.column);
  });
}

const Occurrence* SymbolIndex::occurrence_at(SourceId file, std::uint32_t line, std::uint32_t column) const {
  auto key = [this](std::size_t i) {
    const Location& l = occurrences_[i].location;
    return std::make_pair(l.file.index, l.line);
  };
  const std::pair<std::int32_t, std::uint32_t> wanted{file.index, line};
  auto first = std::lower_bound(by_position_.begin(), by_position_.end(), wanted,
                                [&](std::size_t i, const auto& w) { return key(i) < w; });
  for (auto it = first; it != by_position_.end() && key(*it) == wanted; ++it) {
    const Occurrence& o = occurrences_[*it];
    // the cursor right after the id still names it (as editors expect)
    if (column >= o.location.column && column < o.location.column + std::max<std::uint32_t>(o.length, 1) + 1) {
      return &o;
    }
  }
  return nullptr;
}

const Declaration* SymbolIndex::declaration(IdSpace space, const std::string& id) const {
  auto it = by_id_.find({space, id});
  return it == by_id_.end() ? nullptr : &declarations_[it->second];
}

std::vector<const Occurrence*> SymbolIndex::occurrences(IdSpace space, const std::string& id) const {
  std::vector<const Occurrence*> out;
  for (const Occurrence& o : occurrences_) {
    if (o.space == space && o.id == id) out.push_back(&o);
  }
  return out;
}

std::vector<const Declaration*> SymbolIndex::arcs_of(const std::string& transition) const {
  std::vector<const Declaration*> out;
  for (const Declaration& d : declarations_) {
    if (const auto* in = std::get_if<ast::InputArc>(&d.element->node); in && in->transition.text == transition) {
      out.push_back(&d);
    } else if (const auto* o = std::get_if<ast::OutputArc>(&d.element->node); o && o->transition.text == transition) {
      out.push_back(&d);
    }
  }
  return out;
}

std::optional<std::string> SymbolIndex::describe(IdSpace space, const std::string& id) const {
  const Declaration* d = declaration(space, id);
  if (d == nullptr) return std::nullopt;
  const std::string inside = d->parent ? fmt::format(" (inside composite mission {})", *d->parent) : std::string();
  struct Visitor {
    const SymbolIndex& index;
    const std::string& inside;
    std::string operator()(const ast::Mission& m) const {
      std::string head = fmt::format("mission {}{}{}", m.mid.text, m.name ? " \"" + *m.name + "\"" : "", inside);
      if (m.primitive) return fmt::format("{}: primitive {}", head, describe_primitive(*m.primitive));
      return fmt::format("{}: composite, {} element{}", head, m.children.size(), m.children.size() == 1 ? "" : "s");
    }
    std::string operator()(const ast::Transition& t) const {
      std::string inputs, outputs;
      for (const Declaration* arc : index.arcs_of(t.id.text)) {
        if (const auto* in = std::get_if<ast::InputArc>(&arc->element->node)) {
          inputs += fmt::format("\n- iarc {}: {} -> {} {}", in->id.text, in->mission.text, t.id.text,
                                describe_condition(*in));
        } else {
          const auto& out = std::get<ast::OutputArc>(arc->element->node);
          outputs += fmt::format("\n- oarc {}: {} -> {}", out.id.text, t.id.text, out.mission.text);
        }
      }
      return fmt::format("transition {}{}\n\ninput arcs:{}\n\noutput arcs:{}", t.id.text, inside,
                         inputs.empty() ? " none" : inputs, outputs.empty() ? " none" : outputs);
    }
    std::string operator()(const ast::InputArc& a) const {
      return fmt::format("input arc {}{}: mission {} -> transition {} {}", a.id.text, inside, a.mission.text,
                         a.transition.text, describe_condition(a));
    }
    std::string operator()(const ast::OutputArc& a) const {
      return fmt::format("output arc {}{}: transition {} -> mission {}", a.id.text, inside, a.transition.text,
                         a.mission.text);
    }
    std::string operator()(const ast::Token& t) const {
      return fmt::format("task {} of mission {}, with a token", t.task.text, t.mission.text);
    }
    std::string operator()(const ast::Task& t) const {
      return fmt::format("task {} of mission {}, without a token", t.task.text, t.mission.text);
    }
  };
  return std::visit(Visitor{*this, inside}, d->element->node);
}

}  // namespace csl::editor
