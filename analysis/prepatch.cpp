#include "analysis/prepatch.h"

#include <fmt/format.h>

#include <set>
#include <unordered_set>
#include <variant>

#include "analysis/codes.h"
#include "runtime/core/firing.h"
#include "runtime/core/patch.h"

namespace csl::analysis {
namespace {

struct Focus {
  std::vector<ir::MissionId> missions;
  std::vector<ir::TransitionId> transitions;
};

// Element and mission ids a command names (at any depth of an added subtree).
void names_of(const ast::Element& e, std::vector<std::string>& out) {
  std::visit(
      [&](const auto& node) {
        using T = std::decay_t<decltype(node)>;
        if constexpr (std::is_same_v<T, ast::Mission>) {
          out.push_back(node.mid.text);
          for (const ast::Element& child : node.children) names_of(child, out);
        } else if constexpr (std::is_same_v<T, ast::Transition>) {
          out.push_back(node.id.text);
        } else if constexpr (std::is_same_v<T, ast::InputArc>) {
          out.insert(out.end(), {node.id.text, node.mission.text, node.transition.text});
        } else if constexpr (std::is_same_v<T, ast::OutputArc>) {
          out.insert(out.end(), {node.id.text, node.mission.text, node.transition.text});
        } else {
          out.push_back(node.mission.text);  // TOKEN, TASK
        }
      },
      e.node);
}

std::vector<std::string> touched_names(const runtime::CslState& before, const ast::RplProgram& program,
                                       const runtime::PatchResult& result) {
  std::vector<std::string> names;
  for (const ast::Command& command : program.commands) {
    if (const auto* add = std::get_if<ast::AddCommand>(&command.action)) {
      names_of(add->element, names);
    } else if (const auto* del = std::get_if<ast::DeleteCommand>(&command.action)) {
      names.push_back(del->target.text);
      ir::TaskId task = before.find_task(del->target.text);
      if (task.valid()) names.push_back(before.task(task).mission_id);
    } else {
      const auto& update = std::get<ast::UpdateCommand>(command.action);
      names.push_back(update.target.text);
      if (const auto* arc = std::get_if<ast::InputArc>(&update.replacement)) {
        names.insert(names.end(), {arc->mission.text, arc->transition.text});
      }
    }
  }
  for (const runtime::PatchEffect& effect : result.effects) {
    names.push_back(effect.id);
    if (effect.kind != runtime::PatchEffect::Kind::ReleasedAgent) names.push_back(effect.detail);
  }
  return names;
}

void resolve(const ir::Net& net, const std::vector<std::string>& names, Focus& focus) {
  for (const std::string& name : names) {
    std::optional<ir::ElementRef> ref = net.find(name);
    if (!ref) continue;
    switch (ref->kind) {
      case ir::ElementKind::Mission: focus.missions.push_back(ref->mission()); break;
      case ir::ElementKind::Transition: focus.transitions.push_back(ref->transition()); break;
      case ir::ElementKind::InputArc: focus.transitions.push_back(net.input_arc(ref->input_arc()).transition); break;
      case ir::ElementKind::OutputArc: focus.transitions.push_back(net.output_arc(ref->output_arc()).transition); break;
      case ir::ElementKind::Token:
      case ir::ElementKind::Task: break;
    }
  }
}

// Every live mission and transition in the components of the focus.
Focus expand(const ir::Net& net, const Focus& focus) {
  const ComponentMap map = component_map(net);
  std::vector<char> wanted(static_cast<std::size_t>(map.count), 0);
  for (ir::MissionId m : focus.missions) {
    if (m.slot() < map.mission.size() && map.mission[m.slot()] >= 0) wanted[static_cast<std::size_t>(map.mission[m.slot()])] = 1;
  }
  for (ir::TransitionId t : focus.transitions) {
    if (t.slot() < map.transition.size() && map.transition[t.slot()] >= 0) {
      wanted[static_cast<std::size_t>(map.transition[t.slot()])] = 1;
    }
  }
  Focus out;
  for (std::size_t i = 0; i < map.mission.size(); ++i) {
    if (map.mission[i] >= 0 && wanted[static_cast<std::size_t>(map.mission[i])]) out.missions.emplace_back(static_cast<std::int32_t>(i));
  }
  for (std::size_t i = 0; i < map.transition.size(); ++i) {
    if (map.transition[i] >= 0 && wanted[static_cast<std::size_t>(map.transition[i])]) {
      out.transitions.emplace_back(static_cast<std::int32_t>(i));
    }
  }
  return out;
}

std::string key(const Finding& f) { return f.code + '\x1f' + f.element + '\x1f' + f.message; }

void diff_changes(const ast::RplProgram& program, const runtime::PatchResult& result, PrePatchReport& report) {
  for (std::size_t i = 0; i < program.commands.size(); ++i) {
    const ast::Command& command = program.commands[i];
    const std::size_t index = i + 1;
    if (const auto* add = std::get_if<ast::AddCommand>(&command.action)) {
      std::vector<const ast::Element*> work = {&add->element};
      while (!work.empty()) {
        const ast::Element* e = work.back();
        work.pop_back();
        report.changes.push_back({ElementChange::Kind::Added, e->kind(), e->id().text, index, false, command.location()});
        if (const auto* m = std::get_if<ast::Mission>(&e->node)) {
          for (auto it = m->children.rbegin(); it != m->children.rend(); ++it) work.push_back(&*it);
        }
      }
    } else if (const auto* del = std::get_if<ast::DeleteCommand>(&command.action)) {
      bool element = false;
      for (const runtime::PatchEffect& effect : result.effects) {
        if (effect.command != index) continue;
        std::optional<ir::ElementKind> kind;
        switch (effect.kind) {
          case runtime::PatchEffect::Kind::DeletedMission: kind = ir::ElementKind::Mission; break;
          case runtime::PatchEffect::Kind::DeletedTransition: kind = ir::ElementKind::Transition; break;
          case runtime::PatchEffect::Kind::DeletedInputArc: kind = ir::ElementKind::InputArc; break;
          case runtime::PatchEffect::Kind::DeletedOutputArc: kind = ir::ElementKind::OutputArc; break;
          default: break;
        }
        if (!kind) continue;
        element = true;
        const bool cascade = effect.id != del->target.text;
        report.changes.push_back({ElementChange::Kind::Deleted, *kind, effect.id, index, cascade, command.location()});
        if (cascade && (*kind == ir::ElementKind::InputArc || *kind == ir::ElementKind::OutputArc)) {
          report.cascade_arcs.push_back(effect.id);
        }
      }
      if (!element) {
        ir::ElementKind kind = del->kind.value_or(ir::ElementKind::Task);
        report.changes.push_back({ElementChange::Kind::Deleted, kind, del->target.text, index, false, command.location()});
      }
    } else {
      const auto& update = std::get<ast::UpdateCommand>(command.action);
      ir::ElementKind kind = update.replacement.index() == 0 ? ir::ElementKind::Mission : ir::ElementKind::InputArc;
      report.changes.push_back({ElementChange::Kind::Updated, kind, update.target.text, index, false, command.location()});
    }
  }
  for (const runtime::PatchEffect& effect : result.effects) {
    if (effect.kind == runtime::PatchEffect::Kind::CancelledTask) report.cancelled_tasks.push_back(effect.id);
    if (effect.kind == runtime::PatchEffect::Kind::ReleasedAgent) report.released.push_back({effect.id, effect.detail});
  }
}

}  // namespace

std::string_view to_string(ElementChange::Kind kind) {
  switch (kind) {
    case ElementChange::Kind::Added: return "added";
    case ElementChange::Kind::Deleted: return "deleted";
    case ElementChange::Kind::Updated: return "updated";
  }
  return "?";
}

std::size_t PrePatchReport::warning_count() const {
  std::size_t n = patch_diagnostics.warning_count();
  for (const Finding& f : new_findings) n += f.severity == Severity::Warning ? 1 : 0;
  return n;
}

PrePatchReport check_patch(const runtime::CslState& state, const ast::RplProgram& program,
                           const PrePatchOptions& options) {
  runtime::CslState after = state;
  const runtime::PatchResult result = runtime::apply_patch(after, program, options.now);
  return review_patch(state, after, program, result, options);
}

PrePatchReport review_patch(const runtime::CslState& state, const runtime::CslState& after,
                            const ast::RplProgram& program, const runtime::PatchResult& result,
                            const PrePatchOptions& options) {
  PrePatchReport report;
  report.patch_diagnostics.append(result.diagnostics);
  report.applies = result.applied;
  if (!result.applied) return report;
  diff_changes(program, result, report);

  const std::vector<std::string> names = touched_names(state, program, result);
  Focus touched_before;
  resolve(state.net(), names, touched_before);
  const Focus before_set = expand(state.net(), touched_before);
  Focus touched_after;
  resolve(after.net(), names, touched_after);
  for (ir::MissionId m : before_set.missions) {
    if (after.net().mission(m).alive) touched_after.missions.push_back(m);
  }
  for (ir::TransitionId t : before_set.transitions) {
    if (after.net().transition(t).alive) touched_after.transitions.push_back(t);
  }
  const Focus after_set = expand(after.net(), touched_after);

  AnalysisResult before_result;
  AnalysisResult after_result;
  if (!before_set.missions.empty() || !before_set.transitions.empty()) {
    AnalysisOptions o = options.analysis;
    o.focus_missions = before_set.missions;
    o.focus_transitions = before_set.transitions;
    before_result = analyze(state, o);
  }
  if (!after_set.missions.empty() || !after_set.transitions.empty()) {
    AnalysisOptions o = options.analysis;
    o.focus_missions = after_set.missions;
    o.focus_transitions = after_set.transitions;
    after_result = analyze(after, o);
  }
  report.components_analysed = before_result.components + after_result.components;
  report.approximate = !before_result.all_exact() || !after_result.all_exact();

  std::unordered_set<std::string> before_keys;
  std::unordered_set<std::string> after_keys;
  for (const Finding& f : before_result.findings) before_keys.insert(key(f));
  for (const Finding& f : after_result.findings) after_keys.insert(key(f));
  std::set<std::string> dead_before;
  std::set<std::string> dead_after;
  for (const Finding& f : before_result.findings) {
    if (!after_keys.count(key(f))) report.resolved_findings.push_back(f);
    if (f.code == codes::kDeadTransition) dead_before.insert(f.element);
  }
  for (const Finding& f : after_result.findings) {
    if (!before_keys.count(key(f))) report.new_findings.push_back(f);
    if (f.code == codes::kDeadTransition) dead_after.insert(f.element);
  }
  for (const std::string& t : dead_after) {
    if (!dead_before.count(t)) report.became_dead.push_back(t);
  }
  for (const std::string& t : dead_before) {
    if (!dead_after.count(t) && after.net().find_transition(t).valid()) report.no_longer_dead.push_back(t);
  }
  for (ir::TransitionId t : after_set.transitions) {
    const bool was = t.slot() < state.net().transition_count() && state.net().transition(t).alive &&
                     runtime::is_enabled(state, t, options.now);
    if (!was && runtime::is_enabled(after, t, options.now)) report.enabled_now.push_back(after.net().transition(t).id);
  }

  if (options.timing != nullptr) {
    report.seconds_before = options.timing->seconds_to_finish(state);
    report.seconds_after = options.timing->seconds_to_finish(after);
    if (!report.seconds_after) report.timing_note = "the fleet gave no timing estimate for the patched state";
  } else {
    report.timing_note = "no fleet: no timing estimate";
  }
  return report;
}

bool should_reject(const PrePatchReport& report, bool reject_on_warnings) {
  return !report.applies || (reject_on_warnings && report.warning_count() > 0);
}

void report(const PrePatchReport& r, Diagnostics& diagnostics, bool strict) {
  for (const Diagnostic& d : r.patch_diagnostics.all()) {
    Diagnostic& copy = diagnostics.report(strict && d.severity == Severity::Warning ? Severity::Error : d.severity,
                                          d.location, d.message, d.code);
    copy.notes = d.notes;
  }
  if (!r.applies) {
    diagnostics.error(Location{}, "the patch does not apply: nothing was checked", std::string(codes::kPatchRejected));
    return;
  }
  for (const Finding& f : r.new_findings) report(f, diagnostics, strict);
  Location none;
  if (!r.cancelled_tasks.empty()) {
    std::string released;
    for (const ReleasedVehicle& v : r.released) released += fmt::format("{}{} (task {})", released.empty() ? "" : ", ", v.agent, v.task);
    Diagnostic& d = diagnostics.report(Severity::Note, none,
                                       fmt::format("the patch cancels {} task(s): {}", r.cancelled_tasks.size(),
                                                   fmt::join(r.cancelled_tasks, ", ")),
                                       std::string(codes::kPatchCancels));
    if (!released.empty()) d.notes.push_back({none, "vehicles released: " + released});
  }
  if (!r.cascade_arcs.empty()) {
    diagnostics.report(Severity::Note, none,
                       fmt::format("the patch deletes arcs by cascade: {}", fmt::join(r.cascade_arcs, ", ")),
                       std::string(codes::kPatchCascade));
  }
  if (!r.seconds_after) diagnostics.report(Severity::Note, none, r.timing_note, std::string(codes::kNoTiming));
}

}  // namespace csl::analysis
