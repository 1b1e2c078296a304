#pragma once
// For the tests of the readers' fast paths: a dump of a document AST that shows every
// value exactly and every location, references' included (ir/ast_dump.h shows the
// elements' only), so that two readers can be compared for identical output.
#include <fmt/format.h>

#include <optional>
#include <string>
#include <vector>

#include "ir/ast.h"
#include "ir/ast_dump.h"

namespace csl::testing {

inline std::string loc(const Location& l) { return fmt::format("@{}:{}", l.line, l.column); }
inline std::string ref(const ast::Ref& r) { return "'" + r.text + "'" + loc(r.location); }
inline std::string num(double v) { return fmt::format("{:a}", v); }  // exact

inline void dump(const std::vector<ast::Element>& elements, std::string& out);

inline void dump(const ast::Element& e, std::string& out) {
  if (const auto* m = std::get_if<ast::Mission>(&e.node)) {
    out += "MISSION " + ref(m->mid) + loc(m->location) + (m->name ? " name='" + *m->name + "'" : "") + "\n";
    if (m->primitive) {
      const ast::Primitive& p = *m->primitive;
      out += fmt::format(" PRIM {} {} {} {} {} {}\n", static_cast<int>(p.behavior), p.dimension, p.reference,
                         p.radius ? num(*p.radius) : "-", p.width ? num(*p.width) : "-", loc(p.location));
      if (p.at_signal) out += " AT_SIGNAL " + ref(*p.at_signal) + "\n";
      for (const ast::Point& pt : p.points) {
        out += fmt::format("  PT {} {} {} {}\n", num(pt.lat), num(pt.lon), pt.alt ? num(*pt.alt) : "-", loc(pt.location));
      }
    }
    out += " {\n";
    dump(m->children, out);
    out += " }\n";
  } else if (const auto* t = std::get_if<ast::Transition>(&e.node)) {
    out += "TRANSITION " + ref(t->id) + loc(t->location) + "\n";
  } else if (const auto* a = std::get_if<ast::InputArc>(&e.node)) {
    out += "IARC " + ref(a->id) + ref(a->mission) + ref(a->transition) + loc(a->location);
    if (const auto* s = std::get_if<ast::StatusCondition>(&a->condition.test)) {
      out += fmt::format(" status {} {}", static_cast<int>(s->status), static_cast<int>(s->scope));
    } else if (const auto* timer = std::get_if<ast::TimerCondition>(&a->condition.test)) {
      out += " timer " + num(timer->seconds);
    } else {
      out += " signal " + ref(std::get<ast::SignalCondition>(a->condition.test).name);
    }
    out += loc(a->condition.location) +
           fmt::format(" {} {} {}\n", static_cast<int>(a->action), a->action_written, a->clear_signal);
  } else if (const auto* o = std::get_if<ast::OutputArc>(&e.node)) {
    out += "OARC " + ref(o->id) + ref(o->transition) + ref(o->mission) + loc(o->location) + "\n";
  } else if (const auto* k = std::get_if<ast::Token>(&e.node)) {
    out += "TOKEN " + ref(k->mission) + ref(k->task) + loc(k->location) + "\n";
  } else if (const auto* task = std::get_if<ast::Task>(&e.node)) {
    out += "TASK " + ref(task->mission) + ref(task->task) + loc(task->location) + "\n";
  }
}

inline void dump(const std::vector<ast::Element>& elements, std::string& out) {
  for (const ast::Element& e : elements) dump(e, out);
}

inline std::string full_dump(const std::optional<ast::Document>& document) {
  if (!document) return "(none)";
  std::string out = "doc" + loc(document->location()) + "\n";
  if (const auto* mcl = std::get_if<ast::MclDocument>(&document->body)) {
    dump(mcl->elements, out);
  } else {
    out += ast::dump(*document);
  }
  return out;
}

}  // namespace csl::testing
