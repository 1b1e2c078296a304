#include "ir/ast_dump.h"

#include <fmt/format.h>

#include "support/numbers.h"

namespace csl::ast {
namespace {

class Dumper {
 public:
  explicit Dumper(bool with_locations) : with_locations_(with_locations) {}

  void line(int depth, const std::string& text, const Location& where) {
    out_.append(static_cast<std::size_t>(depth) * 2, ' ');
    out_ += text;
    if (with_locations_) out_ += fmt::format(" @{}:{}", where.line, where.column);
    out_ += '\n';
  }

  void primitive(int depth, const Primitive& p) {
    std::string text = fmt::format("{} dimension={} ({}) reference={}", ir::to_string(p.behavior),
                                   p.dimension, ir::to_string(p.kind()), p.reference);
    if (p.radius) text += " radius=" + format_number(*p.radius);
    if (p.width) text += " width=" + format_number(*p.width);
    if (p.at_signal) text += " at_signal=" + p.at_signal->text;
    line(depth, text, p.location);
    for (const Point& pt : p.points) {
      std::string t = fmt::format("POINT lat={} lon={}", format_number(pt.lat), format_number(pt.lon));
      if (pt.alt) t += " alt=" + format_number(*pt.alt);
      line(depth + 1, t, pt.location);
    }
  }

  void condition(int depth, const Condition& c) {
    if (const auto* s = std::get_if<StatusCondition>(&c.test)) {
      line(depth, fmt::format("CONDITION onStatus={} scope={}", ir::to_string(s->status),
                              ir::to_string(s->scope)), c.location);
    } else if (const auto* t = std::get_if<TimerCondition>(&c.test)) {
      line(depth, fmt::format("CONDITION timer={}", format_number(t->seconds)), c.location);
    } else {
      line(depth, fmt::format("CONDITION signal={}", std::get<SignalCondition>(c.test).name.text),
           c.location);
    }
  }

  void element(int depth, const Element& e) {
    struct Visitor {
      Dumper& d;
      int depth;
      void operator()(const Mission& m) const {
        std::string t = fmt::format("MISSION mid={}", m.mid.text);
        if (m.name) t += fmt::format(" name=\"{}\"", *m.name);
        t += m.is_primitive() ? " primitive" : " composite";
        d.line(depth, t, m.location);
        if (m.primitive) d.primitive(depth + 1, *m.primitive);
        for (const Element& child : m.children) d.element(depth + 1, child);
      }
      void operator()(const Transition& t) const {
        d.line(depth, fmt::format("TRANSITION id={}", t.id.text), t.location);
      }
      void operator()(const InputArc& a) const {
        d.line(depth, fmt::format("IARC id={} mission={} transition={} remove={}{}", a.id.text,
                                  a.mission.text, a.transition.text, ir::to_string(a.action),
                                  a.clear_signal ? " clear" : ""),
               a.location);
        d.condition(depth + 1, a.condition);
      }
      void operator()(const OutputArc& a) const {
        d.line(depth, fmt::format("OARC id={} transition={} mission={}", a.id.text,
                                  a.transition.text, a.mission.text), a.location);
      }
      void operator()(const Token& t) const {
        d.line(depth, fmt::format("TOKEN mid={} id={}", t.mission.text, t.task.text), t.location);
      }
      void operator()(const Task& t) const {
        d.line(depth, fmt::format("TASK mid={} id={}", t.mission.text, t.task.text), t.location);
      }
    };
    std::visit(Visitor{*this, depth}, e.node);
  }

  void command(const Command& c) {
    struct Visitor {
      Dumper& d;
      void operator()(const AddCommand& a) const {
        std::string t = "ADD";
        if (a.parent) t += " parent=" + a.parent->text;
        d.line(1, t, a.location);
        d.element(2, a.element);
      }
      void operator()(const DeleteCommand& del) const {
        std::string t = "DELETE id=" + del.target.text;
        if (del.kind) t += fmt::format(" kind={}", ir::to_string(*del.kind));
        d.line(1, t, del.location);
      }
      void operator()(const UpdateCommand& u) const {
        d.line(1, "UPDATE id=" + u.target.text, u.location);
        std::visit([&](const auto& n) { d.element(2, Element{n}); }, u.replacement);
      }
    };
    std::visit(Visitor{*this}, c.action);
  }

  std::string take() { return std::move(out_); }

 private:
  bool with_locations_;
  std::string out_;
};

}  // namespace

std::string dump(const Document& document, bool with_locations) {
  Dumper d(with_locations);
  if (const auto* mcl = std::get_if<MclDocument>(&document.body)) {
    d.line(0, "MCL", mcl->location);
    for (const Element& e : mcl->elements) d.element(1, e);
  } else {
    const auto& rpl = std::get<RplProgram>(document.body);
    d.line(0, "RPL", rpl.location);
    for (const Command& c : rpl.commands) d.command(c);
  }
  return d.take();
}

}  // namespace csl::ast
