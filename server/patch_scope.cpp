#include "server/patch_scope.h"

#include <fmt/format.h>

#include <set>

namespace csl::server {
namespace {

class ScopeCheck {
 public:
  ScopeCheck(const runtime::CslState& state, const std::vector<std::string>& scope)
      : net_(state.net()), state_(state), scope_(scope.begin(), scope.end()) {}

  // The composite `id` is a scope or lies inside one (or was added into one just now).
  [[nodiscard]] bool composite_inside(const std::string& id) const {
    if (scope_.contains(id) || added_.contains(id)) return true;
    ir::MissionId m = net_.find_mission(id);
    return m.valid() && mission_inside(net_.mission(m).parent);
  }
  // A member of scope `parent` (none: the top level) is inside.
  [[nodiscard]] bool mission_inside(ir::MissionId parent) const {
    for (ir::MissionId m = parent; m.valid(); m = net_.mission(m).parent) {
      if (scope_.contains(net_.mission(m).id)) return true;
    }
    return false;
  }
  [[nodiscard]] bool mission_id_inside(const std::string& id) const {
    if (added_.contains(id)) return true;
    ir::MissionId m = net_.find_mission(id);
    return m.valid() && mission_inside(net_.mission(m).parent);
  }

  // The element `id` (of `kind`, when given) is declared inside.
  [[nodiscard]] bool element_inside(const std::string& id,
                                    std::optional<ir::ElementKind> kind) const {
    if (kind == ir::ElementKind::Token || kind == ir::ElementKind::Task) {
      runtime::TaskId t = state_.find_task(id);
      if (!t.valid()) return false;
      const ir::MissionId m = state_.task(t).mission;
      return m.valid() && mission_inside(net_.mission(m).parent);
    }
    if (added_.contains(id)) return true;
    auto ref = net_.find(id);
    if (!ref) return false;
    switch (ref->kind) {
      case ir::ElementKind::Mission: return mission_inside(net_.mission(ref->mission()).parent);
      case ir::ElementKind::Transition:
        return mission_inside(net_.transition(ref->transition()).scope);
      case ir::ElementKind::InputArc: return mission_inside(net_.input_arc(ref->input_arc()).scope);
      case ir::ElementKind::OutputArc:
        return mission_inside(net_.output_arc(ref->output_arc()).scope);
      default: return false;
    }
  }

  void note_added(const ast::Element& element) { added_.insert(element.id().text); }

 private:
  const ir::Net& net_;
  const runtime::CslState& state_;
  std::set<std::string, std::less<>> scope_;
  std::set<std::string, std::less<>> added_;
};

std::string scope_list(const std::vector<std::string>& scope) {
  std::string out;
  for (const std::string& s : scope) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

std::optional<ScopeViolation> scope_violation(const runtime::CslState& state,
                                              const ast::RplProgram& program,
                                              const std::vector<std::string>& scope) {
  ScopeCheck check(state, scope);
  for (std::size_t i = 0; i < program.commands.size(); ++i) {
    const ast::Command& command = program.commands[i];
    std::string verb, element;
    bool inside = false;
    if (const auto* add = std::get_if<ast::AddCommand>(&command.action)) {
      verb = fmt::format("ADD {}", ir::to_string(add->element.kind()));
      element = add->element.id().text;
      const auto kind = add->element.kind();
      if (kind == ir::ElementKind::Token || kind == ir::ElementKind::Task) {
        const ast::Ref& mission = kind == ir::ElementKind::Token
                                      ? std::get<ast::Token>(add->element.node).mission
                                      : std::get<ast::Task>(add->element.node).mission;
        inside = check.mission_id_inside(mission.text);
      } else {
        inside = add->parent && check.composite_inside(add->parent->text);
      }
      if (inside) check.note_added(add->element);
    } else if (const auto* del = std::get_if<ast::DeleteCommand>(&command.action)) {
      verb = "DELETE";
      element = del->target.text;
      inside = check.element_inside(element, del->kind);
    } else {
      const auto& update = std::get<ast::UpdateCommand>(command.action);
      verb = "UPDATE";
      element = update.target.text;
      inside = check.element_inside(element, std::nullopt);
    }
    if (!inside) {
      return ScopeViolation{i + 1, element, command.location(),
                            fmt::format("command {} ({} '{}'): '{}' is outside your scope ({})",
                                        i + 1, verb, element, element, scope_list(scope))};
    }
  }
  return std::nullopt;
}

}  // namespace csl::server
