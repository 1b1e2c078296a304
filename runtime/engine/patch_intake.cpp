#include "runtime/engine/patch_intake.h"

#include <fmt/format.h>

#include <optional>

#include "runtime/core/patch.h"
#include "runtime/engine/content_hash.h"
#include "runtime/engine/core_records.h"
#include "runtime/engine/document_source.h"
#include "support/diagnostic_printer.h"
#include "support/numbers.h"

namespace csl::runtime {
namespace {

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

}  // namespace

PatchIntake take_patch(CslState& state, SourceManager& sources, const RplPoll& poll,
                       std::int64_t cycle, double now, PatchReviewer* reviewer,
                       const ApplyPatch& apply) {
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
  auto program = parse_rpl(sources, poll.path, poll.text, diags, state.net().max_depth());
  if (!program) {
    r.diagnostics = diagnostics_text(sources, diags);
    out.rejection_text = rejection_header(r) + r.diagnostics;
    return out;
  }
  // The copy the reviewer sees, and the state after an accepted review.
  std::optional<CslState> after;
  if (reviewer != nullptr) after.emplace(state);
  PatchResult result = apply(after ? *after : state, *program, now);
  if (after && result.applied) {
    PatchReview review = reviewer->review(state, *after, *program, result, now);
    diags.append(review.diagnostics);
    if (!review.accept) {
      r.diagnostics = diagnostics_text(sources, diags);
      out.rejection_text = rejection_header(r) + r.diagnostics;
      return out;
    }
    state = std::move(*after);
  }
  diags.append(result.diagnostics);
  r.diagnostics = diagnostics_text(sources, diags);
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
