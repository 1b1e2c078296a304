#pragma once
// Taking in what the CCS reports (section 3: legal status moves only).
#include <string>
#include <vector>

#include "runtime/core/ccs_report.h"
#include "runtime/core/csl_state.h"

namespace csl::runtime {

struct IgnoredUpdate {
  std::string task_id;  // for a RESOURCE record: its agent id
  std::string reason;  // "unknown task", "task is done", "illegal move todo -> cancelled", ...
};

struct CcsApplyResult {
  std::vector<StatusChange> changes;  // in report order
  std::vector<IgnoredUpdate> ignored;
};

// Legal moves: todo -> assigned, assigned -> done, assigned -> todo, and todo -> done
// (taken as todo -> assigned -> done: two changes). Agent/step/cost of a non-terminal task
// are taken as reported. Never from a terminal status; never to cancelled; unknown tasks
// ignored; a record whose step is below -1 or whose cost is not a finite number of
// metres >= 0 ignored. The Resource_State, if present, replaces the stored one, less the
// RESOURCE records with a number out of range (ir::resource_problem), which are ignored.
CcsApplyResult apply_ccs_report(CslState& state, const CcsReport& report, double now);

}  // namespace csl::runtime
