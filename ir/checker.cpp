#include "ir/checker.h"

#include <algorithm>
#include <string>
#include <string_view>
#include <unordered_map>

#include "ir/checker_messages.h"
#include "ir/net_builder.h"
#include "ir/primitive_check.h"
#include "ir/signal_names.h"

namespace csl::ir {
namespace {

struct MissionInfo {
  bool primitive = false;
  Location location;
};

using MissionMap = std::unordered_map<std::string, MissionInfo>;

std::size_t count_missions(const std::vector<ast::Element>& elements) {
  std::size_t n = 0;
  for (const ast::Element& e : elements) {
    if (const auto* m = std::get_if<ast::Mission>(&e.node)) n += 1 + count_missions(m->children);
  }
  return n;
}

void collect_missions(const std::vector<ast::Element>& elements, MissionMap& out) {
  for (const ast::Element& e : elements) {
    if (const auto* m = std::get_if<ast::Mission>(&e.node)) {
      out.emplace(m->mid.text, MissionInfo{m->is_primitive(), m->location});
      if (!m->is_primitive()) collect_missions(m->children, out);
    }
  }
}

std::vector<std::string> primitive_ids(const MissionMap& missions) {
  std::vector<std::string> out;
  for (const auto& [id, info] : missions) {
    if (info.primitive) out.emplace_back(id);
  }
  std::sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) { return natural_less(a, b); });
  return out;
}

// TOKEN and TASK at the top level: mission exists and is primitive; task ids unique.
void check_initial_tasks(const ast::MclDocument& doc, const MissionMap& missions, Diagnostics& diags) {
  const Words words(doc.syntax);
  std::unordered_map<std::string, const ast::Element*> seen;
  seen.reserve(doc.elements.size());
  std::vector<std::string> primitives;
  bool primitives_ready = false;
  auto hint = [&](const std::string& wrong) {
    if (!primitives_ready) {
      primitives = primitive_ids(missions);
      primitives_ready = true;
    }
    return known_ids_hint("primitive missions", wrong, primitives);
  };
  for (const ast::Element& e : doc.elements) {
    if (e.kind() != ElementKind::Token && e.kind() != ElementKind::Task) continue;
    const ast::Ref& mission = e.kind() == ElementKind::Token ? std::get<ast::Token>(e.node).mission
                                                             : std::get<ast::Task>(e.node).mission;
    const ast::Ref& task = e.id();
    auto it = missions.find(mission.text);
    auto what = [&] { return words.element(e.kind()) + " '" + task.text + "'"; };
    if (it == missions.end()) {
      diags.error(mission.location.known() ? mission.location : e.location(),
                  "unknown mission '" + mission.text + "' in " + what() + hint(mission.text));
    } else if (!it->second.primitive) {
      diags.error(mission.location.known() ? mission.location : e.location(),
                  what() + " is in composite mission '" + mission.text +
                      "'; a composite mission is a scope and holds no tasks" + hint(mission.text));
    }
    if (auto [pos, fresh] = seen.emplace(task.text, &e); !fresh) {
      Diagnostic& d = diags.error(task.location.known() ? task.location : e.location(),
                                  "duplicate task id '" + task.text + "': already used by " +
                                      words.element(pos->second->kind()) + " at " +
                                      describe(pos->second->location()));
      d.notes.push_back(DiagnosticNote{pos->second->location(), "task '" + task.text + "' first created here"});
    }
  }
}

// How deep the composites a program adds nest at least, by id: an ADD into one of them
// is at least one deeper, so that a patch of flat ADDs, each one level under the last,
// is refused for nesting deeper than the limit without seeing the controller.
class AddedDepths {
 public:
  // The least depth of an ADD's target scope: 0 at the top level; a parent the program
  // did not add is some mission, so at least 1.
  [[nodiscard]] std::size_t scope_depth(const std::optional<ast::Ref>& parent) const {
    if (!parent) return 0;
    auto it = depth_.find(parent->text);
    return it != depth_.end() ? it->second : 1;
  }
  // Records the composites of an added element (iteratively: its depth is not yet checked).
  void add(const ast::Element& element, std::size_t scope_depth) {
    std::vector<std::pair<const ast::Element*, std::size_t>> todo{{&element, scope_depth + 1}};
    while (!todo.empty()) {
      auto [e, depth] = todo.back();
      todo.pop_back();
      const auto* m = std::get_if<ast::Mission>(&e->node);
      if (m == nullptr || m->is_primitive()) continue;
      depth_[m->mid.text] = depth;
      for (const ast::Element& child : m->children) todo.emplace_back(&child, depth + 1);
    }
  }
  void remove(const std::string& id) { depth_.erase(id); }

 private:
  std::unordered_map<std::string, std::size_t> depth_;
};

}  // namespace

namespace {

// The top-level declarations (every element but TOKEN and TASK), after the checks of
// the TOKENs and TASKs.
std::vector<const ast::Element*> check_tasks_and_declarations(const ast::MclDocument& document,
                                                              Diagnostics& diagnostics) {
  std::vector<const ast::Element*> declarations;
  declarations.reserve(document.elements.size());
  for (const ast::Element& e : document.elements) {
    if (e.kind() != ElementKind::Token && e.kind() != ElementKind::Task) declarations.push_back(&e);
  }
  MissionMap missions;
  missions.reserve(count_missions(document.elements));
  collect_missions(document.elements, missions);
  check_initial_tasks(document, missions, diagnostics);
  check_signal_uses(declarations, diagnostics, document.syntax);
  return declarations;
}

}  // namespace

std::optional<LoadedController> check_mcl(const ast::MclDocument& document, Diagnostics& diagnostics,
                                          std::size_t max_depth) {
  std::size_t errors_before = diagnostics.error_count();
  std::vector<const ast::Element*> declarations = check_tasks_and_declarations(document, diagnostics);

  LoadedController loaded;
  loaded.net.set_max_depth(max_depth);
  bool added =
      add_elements(loaded.net, MissionId::none(), declarations, 0.0, diagnostics, document.syntax).has_value();
  if (!added || diagnostics.error_count() != errors_before) return std::nullopt;

  loaded.tasks.reserve(document.elements.size() - declarations.size());
  for (ElementKind pass : {ElementKind::Token, ElementKind::Task}) {
    for (const ast::Element& e : document.elements) {
      if (e.kind() != pass) continue;
      const ast::Ref& mission = pass == ElementKind::Token ? std::get<ast::Token>(e.node).mission
                                                           : std::get<ast::Task>(e.node).mission;
      loaded.tasks.push_back(InitialTask{e.id().text, loaded.net.find_mission(mission.text),
                                         pass == ElementKind::Token, e.location()});
    }
  }
  return loaded;
}

bool validate_mcl(const ast::MclDocument& document, Diagnostics& diagnostics,
                  std::size_t max_depth) {
  std::size_t errors_before = diagnostics.error_count();
  std::vector<const ast::Element*> declarations = check_tasks_and_declarations(document, diagnostics);
  return check_elements(declarations, diagnostics, document.syntax, max_depth) &&
         diagnostics.error_count() == errors_before;
}

bool check_rpl_standalone(const ast::RplProgram& program, Diagnostics& diagnostics,
                          std::size_t max_depth) {
  std::size_t errors_before = diagnostics.error_count();
  const Words words(program.syntax);
  check_signal_uses(program, diagnostics);
  AddedDepths depths;
  for (std::size_t i = 0; i < program.commands.size(); ++i) {
    const ast::Command& command = program.commands[i];
    std::string where = "command " + std::to_string(i + 1) + " (line " +
                        std::to_string(command.location().line) + "): ";
    Diagnostics local;
    if (const auto* add = std::get_if<ast::AddCommand>(&command.action)) {
      ElementKind kind = add->element.kind();
      if (kind == ElementKind::Token || kind == ElementKind::Task) {
        if (add->parent) {
          const std::string element = words.element(kind);
          local.error(add->parent->location.known() ? add->parent->location : add->location,
                      words.text() ? "'add into' a mission cannot add a " + element + "; a " + element +
                                         " names its mission after 'in' (add it at the top level)"
                                   : "ADD_ACTION of a " + element + " takes no parent; a " + element +
                                         " names its mission with mid");
        }
      } else {
        const ast::Element* element = &add->element;
        std::size_t scope_depth = depths.scope_depth(add->parent);
        check_elements_standalone(std::span<const ast::Element* const>(&element, 1), local,
                                  program.syntax, scope_depth, max_depth);
        depths.add(add->element, scope_depth);
      }
    } else if (const auto* del = std::get_if<ast::DeleteCommand>(&command.action)) {
      depths.remove(del->target.text);
    } else if (const auto* update = std::get_if<ast::UpdateCommand>(&command.action)) {
      if (const auto* m = std::get_if<ast::Mission>(&update->replacement)) {
        if (m->mid.text != update->target.text) {
          local.error(m->mid.location.known() ? m->mid.location : m->location,
                      words.either("UPDATE_ACTION id '", "update of '") + update->target.text +
                          words.either("' differs from its MISSION mid '", "' names mission '") + m->mid.text +
                          "'; they must be equal");
        }
        if (!m->is_primitive()) {
          local.error(m->location,
                      words.text() ? "update replaces a primitive mission: mission '" + m->mid.text +
                                         "' must be '= PRIMITIVE;'; to change a composite, use delete then add"
                                   : "UPDATE_ACTION replaces a primitive mission: MISSION '" + m->mid.text +
                                         "' must hold one TRAVEL or TRACK; to change a composite, "
                                         "use DELETE then ADD");
        } else {
          check_primitive(*m->primitive, m->mid.text, local, program.syntax);
          if (!m->children.empty()) {
            local.error(m->location, words.element(ElementKind::Mission) + " '" + m->mid.text +
                                         "' has a primitive and also child elements");
          }
        }
      } else {
        const auto& arc = std::get<ast::InputArc>(update->replacement);
        if (arc.id.text != update->target.text) {
          local.error(arc.id.location.known() ? arc.id.location : arc.location,
                      words.either("UPDATE_ACTION id '", "update of '") + update->target.text +
                          words.either("' differs from its IARC id '", "' names iarc '") + arc.id.text +
                          "'; they must be equal");
        }
        if (const auto* t = std::get_if<ast::TimerCondition>(&arc.condition.test)) {
          if (!(t->seconds > 0)) {
            local.error(arc.condition.location, words.element(ElementKind::InputArc) + " '" + arc.id.text +
                                                    "': the timer must be a positive number of seconds");
          }
        }
      }
    }
    for (const Diagnostic& d : local.all()) {
      Diagnostic& copy = diagnostics.report(d.severity, d.location, where + d.message, d.code);
      copy.notes = d.notes;
    }
  }
  return diagnostics.error_count() == errors_before;
}

}  // namespace csl::ir
