#include "frontend/text/text_printer.h"

#include <array>

#include <fmt/format.h>

#include "frontend/text/detail/lexical.h"
#include "ir/canonical_order.h"
#include "support/numbers.h"

namespace csl::frontend {
namespace {

using detail::format_id;

std::string_view keyword(ir::ElementKind kind) {
  switch (kind) {
    case ir::ElementKind::Mission: return "mission";
    case ir::ElementKind::Transition: return "transition";
    case ir::ElementKind::InputArc: return "iarc";
    case ir::ElementKind::OutputArc: return "oarc";
    case ir::ElementKind::Token: return "token";
    case ir::ElementKind::Task: return "task";
  }
  return "mission";
}

std::string primitive(const ast::Primitive& p) {
  // The Table I name is "visit point" ... "patrol area"; the dimension picks the second word.
  std::string out = std::string(p.behavior == ir::Behavior::Travel ? (p.dimension == 2 ? "sweep" : "visit")
                                                                   : (p.dimension == 0 ? "loiter" : "patrol"));
  out += p.dimension == 0 ? " point" : p.dimension == 1 ? " line" : " area";
  for (const ast::Point& pt : p.points) {
    out += fmt::format(" ({}, {}", format_number(pt.lat), format_number(pt.lon));
    if (pt.alt) out += " alt " + format_number(*pt.alt);
    out += ')';
  }
  if (p.radius) out += " radius " + format_number(*p.radius);
  if (p.width) out += " width " + format_number(*p.width);
  if (p.reference != "INERTIAL") out += " reference " + format_id(p.reference);
  return out;
}

std::string condition(const ast::Condition& c) {
  if (const auto* s = std::get_if<ast::StatusCondition>(&c.test)) {
    return fmt::format("{} scope {}", ir::to_string(s->status), ir::to_string(s->scope));
  }
  return "timer " + format_number(std::get<ast::TimerCondition>(c.test).seconds);
}

class Printer {
 public:
  std::string take() { return std::move(out_); }

  void mcl(const ast::MclDocument& doc) {
    block("mcl", doc.elements, 0);
  }

  void rpl(const ast::RplProgram& program) {
    if (program.commands.empty()) {
      out_ += "rpl {}\n";
      return;
    }
    out_ += "rpl {\n";
    for (const ast::Command& c : program.commands) command(c);
    out_ += "}\n";
  }

 private:
  void indent(int depth) { out_.append(static_cast<std::size_t>(depth) * 2, ' '); }

  // `head {` elements in canonical order `}`; `head {}` when empty.
  void block(const std::string& head, const std::vector<ast::Element>& elements, int depth) {
    if (elements.empty()) {
      out_ += head + " {}\n";
      return;
    }
    out_ += head + " {\n";
    for (const ast::Element* e : ast::canonical_order(elements)) {
      indent(depth + 1);
      element(*e, depth + 1);
    }
    indent(depth);
    out_ += "}\n";
  }

  // Writes one element from the current position (the indent is already written).
  void element(const ast::Element& e, int depth) {
    struct Visitor {
      Printer& p;
      int depth;
      void operator()(const ast::Mission& m) const {
        std::string head = "mission " + format_id(m.mid.text);
        if (m.name) head += " " + detail::quote(*m.name);
        if (m.primitive) {
          p.out_ += head + " = " + primitive(*m.primitive) + ";\n";
        } else {
          p.block(head, m.children, depth);
        }
      }
      void operator()(const ast::Transition& t) const { p.out_ += "transition " + format_id(t.id.text) + ";\n"; }
      void operator()(const ast::InputArc& a) const {
        p.out_ += fmt::format("iarc {}: {} -> {} when {} remove {};\n", format_id(a.id.text),
                              format_id(a.mission.text), format_id(a.transition.text), condition(a.condition),
                              ir::to_string(a.action));
      }
      void operator()(const ast::OutputArc& a) const {
        p.out_ += fmt::format("oarc {}: {} -> {};\n", format_id(a.id.text), format_id(a.transition.text),
                              format_id(a.mission.text));
      }
      void operator()(const ast::Token& t) const {
        p.out_ += fmt::format("token {} in {};\n", format_id(t.task.text), format_id(t.mission.text));
      }
      void operator()(const ast::Task& t) const {
        p.out_ += fmt::format("task {} in {};\n", format_id(t.task.text), format_id(t.mission.text));
      }
    };
    std::visit(Visitor{*this, depth}, e.node);
  }

  void command(const ast::Command& c) {
    indent(1);
    if (const auto* add = std::get_if<ast::AddCommand>(&c.action)) {
      out_ += "add ";
      if (add->parent) out_ += "into " + format_id(add->parent->text) + ": ";
      element(add->element, 1);
    } else if (const auto* del = std::get_if<ast::DeleteCommand>(&c.action)) {
      out_ += "delete ";
      if (del->kind) out_ += std::string(keyword(*del->kind)) + " ";
      out_ += format_id(del->target.text) + ";\n";
    } else {
      // The UPDATE_ACTION id is the replacement's own id (CSL-SEMANTICS.md section 1).
      const auto& update = std::get<ast::UpdateCommand>(c.action);
      out_ += "update ";
      std::visit([&](const auto& node) { element(ast::Element{node}, 1); }, update.replacement);
    }
  }

  std::string out_;
};

}  // namespace

std::string write_text(const ast::Document& document) {
  Printer printer;
  if (const auto* mcl = std::get_if<ast::MclDocument>(&document.body)) printer.mcl(*mcl);
  else printer.rpl(std::get<ast::RplProgram>(document.body));
  return printer.take();
}

}  // namespace csl::frontend
