#include "ir/signal_names.h"

#include <set>
#include <string>
#include <vector>

#include "ir/checker_messages.h"

namespace csl::ir {
namespace {

class SignalUses {
 public:
  SignalUses(Diagnostics& diagnostics, ast::Syntax syntax)
      : diags_(diagnostics), words_(syntax) {}

  void element(const ast::Element& e) {
    if (const auto* m = std::get_if<ast::Mission>(&e.node)) {
      mission(*m);
    } else if (const auto* a = std::get_if<ast::InputArc>(&e.node)) {
      arc(*a);
    }
  }

  void mission(const ast::Mission& m) {
    if (m.primitive && m.primitive->at_signal) {
      const ast::Primitive& p = *m.primitive;
      const std::string where = words_.element(ElementKind::Mission) + " '" + m.mid.text + "'";
      if (p.dimension != 0) {
        diags_.error(p.location, where + words_.either(": SIGNAL places a point primitive only "
                                                       "(DIMENSION 0), not a ",
                                                       ": 'at signal' places a point primitive "
                                                       "only (visit point, loiter point), not a ") +
                                     std::string(to_string(p.kind())));
      }
      if (!p.points.empty()) {
        diags_.error(p.points.front().location,
                     where + words_.either(": a primitive with SIGNAL has no POINT",
                                           ": a primitive 'at signal' has no points"));
      }
      use(*p.at_signal);
    }
    for (const ast::Element& child : m.children) element(child);
  }

  void arc(const ast::InputArc& a) {
    const auto* signal = std::get_if<ast::SignalCondition>(&a.condition.test);
    if (signal != nullptr) use(signal->name);
    if (a.clear_signal && signal == nullptr) {
      diags_.error(a.location, words_.element(ElementKind::InputArc) + " '" + a.id.text +
                                   words_.either("': ACTION clear applies to signal conditions only",
                                                 "': clear applies to signal conditions only"));
    }
  }

 private:
  void use(const ast::Ref& name) {
    if (!is_signal_name(name.text)) {
      diags_.error(name.location,
                   "'" + name.text + "' is not a signal name: a signal name is a letter or '_' "
                                     "followed by letters, digits and '_'");
      return;
    }
    if (!noted_.insert(name.text).second) return;
    diags_.report(Severity::Note, name.location,
                  "signal '" + name.text + "' is set from outside the controller (the signals "
                  "folder, the server, the fleet); it is false until a source sets it "
                  "(docs/SEMANTICS.md section 10)");
  }

  Diagnostics& diags_;
  Words words_;
  std::set<std::string> noted_;
};

}  // namespace

bool is_signal_name(std::string_view name) {
  if (name.empty()) return false;
  auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!letter(name[0])) return false;
  for (char c : name) {
    if (!letter(c) && !(c >= '0' && c <= '9')) return false;
  }
  return true;
}

void check_signal_uses(std::span<const ast::Element* const> elements, Diagnostics& diagnostics,
                       ast::Syntax syntax) {
  SignalUses uses(diagnostics, syntax);
  for (const ast::Element* e : elements) uses.element(*e);
}

void check_signal_uses(const ast::RplProgram& program, Diagnostics& diagnostics) {
  SignalUses uses(diagnostics, program.syntax);
  for (const ast::Command& command : program.commands) {
    if (const auto* add = std::get_if<ast::AddCommand>(&command.action)) {
      uses.element(add->element);
    } else if (const auto* update = std::get_if<ast::UpdateCommand>(&command.action)) {
      if (const auto* m = std::get_if<ast::Mission>(&update->replacement)) uses.mission(*m);
      if (const auto* a = std::get_if<ast::InputArc>(&update->replacement)) uses.arc(*a);
    }
  }
}

}  // namespace csl::ir
