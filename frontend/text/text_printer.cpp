#include "frontend/text/text_printer.h"

#include <array>

#include <fmt/format.h>

#include "frontend/text/detail/lexical.h"
#include "ir/canonical_order.h"
#include "support/numbers.h"

namespace csl::frontend {
namespace {

using detail::format_id;

std::string primitive(const ast::Primitive& p) {
  // The Table I name is "visit point" ... "patrol area"; the dimension picks the second word.
  std::string out = std::string(p.behavior == ir::Behavior::Travel ? (p.dimension == 2 ? "sweep" : "visit")
                                                                   : (p.dimension == 0 ? "loiter" : "patrol"));
  out += p.dimension == 0 ? " point" : p.dimension == 1 ? " line" : " area";
  if (p.at_signal) out += " at signal " + format_id(p.at_signal->text);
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
  if (const auto* t = std::get_if<ast::TimerCondition>(&c.test)) {
    return "timer " + format_number(t->seconds);
  }
  return "signal " + format_id(std::get<ast::SignalCondition>(c.test).name.text);
}

class Printer {
 public:
  explicit Printer(const CommentLookup* comments) : comments_(comments) {}
  std::string take() { return std::move(out_); }

  void mcl(const ast::MclDocument& doc) {
    own_lines(comments_of(doc.location), &PrintedComments::before, 0);
    block("mcl", doc.elements, 0, doc.location);
    own_lines(comments_of(doc.location), &PrintedComments::after_lines, 0);
  }

  void rpl(const ast::RplProgram& program) {
    const PrintedComments* c = comments_of(program.location);
    own_lines(c, &PrintedComments::before, 0);
    if (program.commands.empty() && (c == nullptr || c->before_close.empty())) {
      out_ += "rpl {}";
      end_line(c, c != nullptr ? c->after_close : std::string());
    } else {
      out_ += "rpl {";
      end_line(c);
      for (const ast::Command& command_ : program.commands) command(command_);
      own_lines(c, &PrintedComments::before_close, 1);
      out_ += "}";
      end_line(nullptr, c != nullptr ? c->after_close : std::string());
    }
    own_lines(c, &PrintedComments::after_lines, 0);
  }

 private:
  void indent(int depth) { out_.append(static_cast<std::size_t>(depth) * 2, ' '); }

  [[nodiscard]] const PrintedComments* comments_of(const Location& location) const {
    return comments_ != nullptr && *comments_ ? (*comments_)(location) : nullptr;
  }
  // Comment lines of one kind, each on its own line at this depth.
  void own_lines(const PrintedComments* c, std::vector<std::string> PrintedComments::*which, int depth) {
    if (c == nullptr) return;
    for (const std::string& line : c->*which) {
      indent(depth);
      out_ += line + "\n";
    }
  }
  // Ends the current line: the comments after it (its own, then a command's, then extra), '\n'.
  void end_line(const PrintedComments* c, const std::string& extra = {}) {
    const std::string* own = c != nullptr ? &c->after : nullptr;
    for (const std::string* text : {own, static_cast<const std::string*>(&pending_after_), &extra}) {
      if (text != nullptr && !text->empty()) out_ += " " + *text;
    }
    pending_after_.clear();
    out_ += '\n';
  }
  void end_line(const Location& location) { end_line(comments_of(location)); }

  // `head {` elements in canonical order `}`; `head {}` when empty.
  void block(const std::string& head, const std::vector<ast::Element>& elements, int depth,
             const Location& owner) {
    const PrintedComments* c = comments_of(owner);
    const std::string after_close = c != nullptr ? c->after_close : std::string();
    if (elements.empty() && (c == nullptr || c->before_close.empty())) {
      out_ += head + " {}";
      end_line(c, after_close);
      return;
    }
    out_ += head + " {";
    end_line(c);
    for (const ast::Element* e : ast::canonical_order(elements)) {
      own_lines(comments_of(e->location()), &PrintedComments::before, depth + 1);
      indent(depth + 1);
      element(*e, depth + 1);
    }
    own_lines(c, &PrintedComments::before_close, depth + 1);
    indent(depth);
    out_ += "}";
    end_line(nullptr, after_close);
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
          p.out_ += head + " = " + primitive(*m.primitive) + ";";
          p.end_line(m.location);
        } else {
          p.block(head, m.children, depth, m.location);
        }
      }
      void operator()(const ast::Transition& t) const {
        p.out_ += "transition " + format_id(t.id.text) + ";";
        p.end_line(t.location);
      }
      void operator()(const ast::InputArc& a) const {
        p.out_ += fmt::format("iarc {}: {} -> {} when {} remove {}{};", format_id(a.id.text),
                              format_id(a.mission.text), format_id(a.transition.text), condition(a.condition),
                              ir::to_string(a.action), a.clear_signal ? " clear" : "");
        p.end_line(a.location);
      }
      void operator()(const ast::OutputArc& a) const {
        p.out_ += fmt::format("oarc {}: {} -> {};", format_id(a.id.text), format_id(a.transition.text),
                              format_id(a.mission.text));
        p.end_line(a.location);
      }
      void operator()(const ast::Token& t) const {
        p.out_ += fmt::format("token {} in {};", format_id(t.task.text), format_id(t.mission.text));
        p.end_line(t.location);
      }
      void operator()(const ast::Task& t) const {
        p.out_ += fmt::format("task {} in {};", format_id(t.task.text), format_id(t.mission.text));
        p.end_line(t.location);
      }
    };
    std::visit(Visitor{*this, depth}, e.node);
  }

  void command(const ast::Command& c) {
    const PrintedComments* comments = comments_of(c.location());
    own_lines(comments, &PrintedComments::before, 1);
    // The command's own end-of-line comment goes on the line of the element it carries.
    pending_after_ = comments != nullptr ? comments->after : std::string();
    indent(1);
    if (const auto* add = std::get_if<ast::AddCommand>(&c.action)) {
      out_ += "add ";
      if (add->parent) out_ += "into " + format_id(add->parent->text) + ": ";
      element(add->element, 1);
    } else if (const auto* del = std::get_if<ast::DeleteCommand>(&c.action)) {
      out_ += "delete ";
      if (del->kind) out_ += std::string(text_keyword(*del->kind)) + " ";
      out_ += format_id(del->target.text) + ";";
      end_line(nullptr);
    } else {
      // The UPDATE_ACTION id is the replacement's own id (docs/SEMANTICS.md section 1).
      const auto& update = std::get<ast::UpdateCommand>(c.action);
      out_ += "update ";
      std::visit([&](const auto& node) { element(ast::Element{node}, 1); }, update.replacement);
    }
  }

  const CommentLookup* comments_;
  std::string pending_after_;  // a command's end-of-line comment, for the line its element ends
  std::string out_;
};

}  // namespace

std::string write_text(const ast::Document& document) { return write_text(document, CommentLookup{}); }

std::string write_text(const ast::Document& document, const CommentLookup& comments) {
  Printer printer(&comments);
  if (const auto* mcl = std::get_if<ast::MclDocument>(&document.body)) printer.mcl(*mcl);
  else printer.rpl(std::get<ast::RplProgram>(document.body));
  return printer.take();
}

std::string_view text_keyword(ir::ElementKind kind) {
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

}  // namespace csl::frontend
