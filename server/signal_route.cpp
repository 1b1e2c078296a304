#include "server/signal_route.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <set>

#include "ir/signal_names.h"
#include "runtime/engine/signal_json.h"

namespace csl::server {
namespace {

// Declared in a scope's composite or below it: the rule of patch_scope.h.
bool inside(const ir::Net& net, ir::MissionId parent, const std::set<std::string>& scope) {
  for (ir::MissionId m = parent; m.valid(); m = net.mission(m).parent) {
    if (scope.contains(net.mission(m).id)) return true;
  }
  return false;
}

}  // namespace

std::optional<std::string> signal_scope_violation(const runtime::CslState& state,
                                                  const std::string& name, const User& user) {
  if (user.role != Role::Operator || user.scope.empty()) return std::nullopt;
  const std::set<std::string> scope(user.scope.begin(), user.scope.end());
  const ir::Net& net = state.net();
  std::size_t uses = 0;
  for (std::size_t i = 0; i < net.input_arc_count(); ++i) {
    const ir::InputArcNode& arc = net.input_arc(ir::InputArcId(static_cast<std::int32_t>(i)));
    const auto* signal = std::get_if<ast::SignalCondition>(&arc.condition.test);
    if (!arc.alive || signal == nullptr || signal->name.text != name) continue;
    ++uses;
    if (!inside(net, arc.scope, scope)) {
      return fmt::format("signal '{}' is read by input arc '{}', outside your scope ({})", name,
                         arc.id, fmt::join(user.scope, ", "));
    }
  }
  for (std::size_t i = 0; i < net.mission_count(); ++i) {
    const ir::MissionNode& m = net.mission(ir::MissionId(static_cast<std::int32_t>(i)));
    if (!m.alive || !m.primitive || !m.primitive->at_signal || m.primitive->at_signal->text != name) {
      continue;
    }
    ++uses;
    if (!inside(net, m.parent, scope)) {
      return fmt::format("signal '{}' places mission '{}', outside your scope ({})", name, m.id,
                         fmt::join(user.scope, ", "));
    }
  }
  if (uses == 0) {
    return fmt::format("signal '{}' is used by nothing in your scope ({}): a scoped operator sets "
                       "only the signals its composites use",
                       name, fmt::join(user.scope, ", "));
  }
  return std::nullopt;
}

SignalAnswer post_signal(const User& user, const runtime::CslState& state, const std::string& name,
                         std::string_view body, runtime::SignalQueue* queue) {
  if (user.role == Role::Viewer) {
    return {403, fmt::format("user '{}' is a viewer: setting signals needs the operator or admin "
                             "role",
                             user.name)};
  }
  if (!ir::is_signal_name(name)) {
    return {400, fmt::format("'{}' is not a signal name (a letter or '_', then letters, digits "
                             "and '_')",
                             name)};
  }
  std::string error;
  auto update = runtime::parse_signal_json(body, name, "server:" + user.name, error);
  if (!update) return {400, error};
  if (auto violation = signal_scope_violation(state, name, user)) return {403, *violation};
  if (queue == nullptr) return {503, "this server takes no signals"};
  const std::string what = fmt::format("signal '{}' {}: queued for the next cycle", name,
                                       update->value ? "set" : "cleared");
  if (!queue->push(std::move(*update))) {
    return {503, "too many signals are waiting for the engine's next cycle; try again"};
  }
  return {202, what};
}

}  // namespace csl::server
