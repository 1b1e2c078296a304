#pragma once
// The pre-patch check (the paper's conclusion: "model checking, safety verification, or
// timing estimates ... before any RPL changes are sent to the Publisher"). Given the
// state before and after an RPL program (applied once, by the caller or by check_patch),
// it reports what changes: the diff, the tasks cancelled and vehicles released, the
// arcs deleted by cascade, transitions that become dead, stop being dead or are enabled at
// once, new (and resolved) analysis findings, and a timing estimate. Only the components
// of the controller that the patch touches are analysed, before and after, so the check
// costs little more than copying the state. The states themselves are never changed.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "analysis/analyze.h"
#include "analysis/timing.h"
#include "ir/ast.h"
#include "runtime/core/patch.h"
#include "runtime/core/csl_state.h"
#include "support/diagnostics.h"

namespace csl::analysis {

struct ElementChange {
  enum class Kind { Added, Deleted, Updated };
  Kind kind = Kind::Added;
  ir::ElementKind element = ir::ElementKind::Mission;
  std::string id;            // element id, or the task id for TOKEN/TASK
  std::size_t command = 0;   // 1-based
  bool cascade = false;      // deleted with another element, not named by the command
  Location location;         // the command
};
std::string_view to_string(ElementChange::Kind kind);  // "added" "deleted" "updated"

struct ReleasedVehicle {
  std::string task;
  std::string agent;
};

struct PrePatchOptions {
  AnalysisOptions analysis;
  double now = 0;                       // the time of the cycle the patch would apply in
  TimingEstimator* timing = nullptr;    // none: "no fleet: no timing estimate"
};

struct PrePatchReport {
  bool applies = false;
  Diagnostics patch_diagnostics;        // what apply_patch said (errors: nothing applies)
  std::vector<ElementChange> changes;   // command order
  std::vector<std::string> cancelled_tasks;
  std::vector<ReleasedVehicle> released;
  std::vector<std::string> cascade_arcs;     // arcs deleted by a cascade
  std::vector<std::string> became_dead;      // transitions
  std::vector<std::string> no_longer_dead;
  std::vector<std::string> enabled_now;      // enabled right after the patch, not before
  std::vector<Finding> new_findings;         // in the analysis after, not before
  std::vector<Finding> resolved_findings;    // before, not after
  bool approximate = false;                  // some analysed part was not exact
  std::size_t components_analysed = 0;
  std::optional<double> seconds_before;
  std::optional<double> seconds_after;
  std::string timing_note;                   // e.g. "no fleet: no timing estimate"
  // New warnings (analysis findings with warning severity, and apply_patch warnings).
  [[nodiscard]] std::size_t warning_count() const;
};

// What `program` did: `after` is `before` with it applied, `result` what apply_patch
// returned (the engine applies each patch once and reviews it, prepatch_reviewer.h).
PrePatchReport review_patch(const runtime::CslState& before, const runtime::CslState& after,
                            const ast::RplProgram& program, const runtime::PatchResult& result,
                            const PrePatchOptions& options);
// What `program` would do: applies it to a copy of `state` and reviews that
// (cslc analyze --patch). `state` is not changed.
PrePatchReport check_patch(const runtime::CslState& state, const ast::RplProgram& program,
                           const PrePatchOptions& options);

// The engine hook's decision: reject a patch that does not apply, and, with
// reject_on_warnings, one whose check found new warnings.
bool should_reject(const PrePatchReport& report, bool reject_on_warnings);

// Diagnostics for the journal / the console: apply errors and warnings, each new finding,
// then notes for cancellations, releases, cascades and the timing estimate.
// strict: the new warnings are reported as errors.
void report(const PrePatchReport& report, Diagnostics& diagnostics, bool strict = false);

}  // namespace csl::analysis
