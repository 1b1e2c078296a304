#pragma once
// The pre-patch check as the engine's patch reviewer (runtime/engine/patch_reviewer.h):
// every patch the engine applies is checked (review_patch, prepatch.h); the new findings
// are journaled with the patch, and with reject_on_warnings a patch whose check finds new
// warnings is rejected (for a higher-level controller that must not break the net).
#include "analysis/prepatch.h"
#include "runtime/engine/patch_reviewer.h"

namespace csl::analysis {

struct PrePatchReviewerOptions {
  double period = 0.25;             // the engine's period, for the timer-below-period warning
  bool reject_on_warnings = false;  // cslrun --reject-patches-with-warnings
};

class PrePatchReviewer final : public runtime::PatchReviewer {
 public:
  explicit PrePatchReviewer(PrePatchReviewerOptions options) : options_(options) {}
  runtime::PatchReview review(const runtime::CslState& before, const runtime::CslState& after,
                              const ast::RplProgram& program, const runtime::PatchResult& result,
                              double now) override;

 private:
  PrePatchReviewerOptions options_;
};

}  // namespace csl::analysis
