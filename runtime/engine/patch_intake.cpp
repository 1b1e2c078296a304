#include "runtime/engine/patch_intake.h"

#include <fmt/format.h>

#include <sstream>

#include "analysis/prepatch.h"
#include "runtime/core/patch.h"
#include "runtime/engine/content_hash.h"
#include "runtime/engine/core_records.h"
#include "runtime/engine/document_source.h"
#include "support/diagnostic_printer.h"
#include "support/numbers.h"

namespace csl::runtime {
namespace {

std::string render(const SourceManager& sources, const Diagnostics& diags) {
  std::ostringstream out;
  print_diagnostics(out, sources, diags);
  return out.str();
}

// The 1-based index of the command the first error lies in: the last command that
// starts at or before the error. Errors before the first command (the core's summary at
// the <RPL> element) do not count. Empty when no error lies in a command.
std::optional<std::int64_t> command_at(const ast::RplProgram& program, const Location& at) {
  std::optional<std::int64_t> index;
  for (std::size_t i = 0; i < program.commands.size(); ++i) {
    Location start = program.commands[i].location();
    if (start.file != at.file || location_less(at, start)) break;
    index = static_cast<std::int64_t>(i + 1);
  }
  return index;
}

std::optional<std::int64_t> failed_command(const ast::RplProgram& program,
                                           const Diagnostics& diags) {
  for (const Diagnostic& d : diags.sorted()) {
    if (d.severity != Severity::Error || !d.location.known()) continue;
    if (auto index = command_at(program, d.location)) return index;
  }
  return std::nullopt;
}

std::string rejection_header(const PatchRecord& r) {
  return fmt::format("{} rejected in cycle {} (time {} s); the folder moves on to {}.xml\n",
                     r.file, r.cycle, format_number(r.time), r.number + 1);
}

// Runs the pre-patch check; its new warnings go into `diags`. True when the policy
// rejects the patch because of them.
bool pre_patch_rejects(const CslState& state, const ast::RplProgram& program, double now,
                       const PrePatchPolicy& policy, Diagnostics& diags) {
  if (!policy.check) return false;
  analysis::PrePatchOptions options;
  options.now = now;
  options.analysis.period = policy.period;
  analysis::PrePatchReport pre = analysis::check_patch(state, program, options);
  if (!pre.applies) return false;  // apply_patch reports why, with the same errors
  for (const analysis::Finding& finding : pre.new_findings) analysis::report(finding, diags);
  if (!analysis::should_reject(pre, policy.reject_on_warnings)) return false;
  diags.error(program.location,
              fmt::format("the pre-patch check found {} new warning(s) and the engine rejects "
                          "patches with warnings (--reject-patches-with-warnings)",
                          pre.warning_count()),
              "patch-has-warnings");
  return true;
}

}  // namespace

PatchIntake take_patch(CslState& state, SourceManager& sources, const RplPoll& poll,
                       std::int64_t cycle, double now, const PrePatchPolicy& policy) {
  PatchIntake out;
  PatchRecord& r = out.record;
  r.number = poll.number;
  r.file = poll.name;
  r.cycle = cycle;
  r.time = now;

  if (poll.status != RplPoll::Status::Ready) {
    r.diagnostics = fmt::format("{}: error: cannot read: {}\n", poll.path, poll.error);
    out.rejection_text = rejection_header(r) + r.diagnostics;
    return out;
  }
  r.hash = content_hash(poll.text);
  r.text = poll.text;

  Diagnostics diags;
  auto program = parse_rpl(sources, poll.path, poll.text, diags);
  if (!program) {
    r.diagnostics = render(sources, diags);
    out.rejection_text = rejection_header(r) + r.diagnostics;
    return out;
  }
  if (pre_patch_rejects(state, *program, now, policy, diags)) {
    r.diagnostics = render(sources, diags);
    out.rejection_text = rejection_header(r) + r.diagnostics;
    return out;
  }
  PatchResult result = apply_patch(state, *program, now);
  diags.append(result.diagnostics);
  r.diagnostics = render(sources, diags);
  if (!result.applied) {
    r.failed_command = failed_command(*program, diags);
    out.rejection_text = rejection_header(r) + r.diagnostics;
    return out;
  }
  r.applied = true;
  for (const PatchEffect& effect : result.effects) {
    if (effect.kind != PatchEffect::Kind::CreatedTask) continue;
    out.events.push_back(created_task_event(effect.id, effect.detail, now, "patch"));
  }
  for (const StatusChange& change : result.status_changes) {
    out.events.push_back(status_change_event(state, change, "patch"));
  }
  return out;
}

}  // namespace csl::runtime
