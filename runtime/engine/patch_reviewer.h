#pragma once
// The engine's hook for checking a patch before it takes effect. The engine applies each
// RPL program once, to a copy of the state, and hands the reviewer the state before, the
// state after and what the application did; the copy replaces the state only when the
// reviewer accepts. The analysis implements it (analysis/prepatch_reviewer.h: the
// pre-patch check); `cslrun` wires the two together. Without a reviewer the engine
// applies patches in place, all or nothing, as the core does.
#include "ir/ast.h"
#include "runtime/core/patch.h"
#include "runtime/core/csl_state.h"
#include "support/diagnostics.h"

namespace csl::runtime {

struct PatchReview {
  bool accept = true;
  // Journaled with the patch: the reviewer's warnings, and why it rejects the patch.
  Diagnostics diagnostics;
};

class PatchReviewer {
 public:
  virtual ~PatchReviewer() = default;
  // `after` is `before` with `program` applied (`result.applied` is true: patches that do
  // not apply are rejected without a review). `now`: the time of the cycle.
  virtual PatchReview review(const CslState& before, const CslState& after,
                             const ast::RplProgram& program, const PatchResult& result,
                             double now) = 0;
};

}  // namespace csl::runtime
