#include "ir/ast.h"

namespace csl::ast {

Location Element::location() const {
  return std::visit([](const auto& n) { return n.location; }, node);
}

const Ref& Element::id() const {
  struct Visitor {
    const Ref& operator()(const Mission& m) const { return m.mid; }
    const Ref& operator()(const Transition& t) const { return t.id; }
    const Ref& operator()(const InputArc& a) const { return a.id; }
    const Ref& operator()(const OutputArc& a) const { return a.id; }
    const Ref& operator()(const Token& t) const { return t.task; }
    const Ref& operator()(const Task& t) const { return t.task; }
  };
  return std::visit(Visitor{}, node);
}

Location Command::location() const {
  return std::visit([](const auto& c) { return c.location; }, action);
}

}  // namespace csl::ast
