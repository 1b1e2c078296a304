#include "analysis/prepatch_reviewer.h"

#include <fmt/format.h>

namespace csl::analysis {

runtime::PatchReview PrePatchReviewer::review(const runtime::CslState& before,
                                              const runtime::CslState& after,
                                              const ast::RplProgram& program,
                                              const runtime::PatchResult& result, double now) {
  PrePatchOptions options;
  options.now = now;
  options.analysis.period = options_.period;
  const PrePatchReport pre = review_patch(before, after, program, result, options);
  runtime::PatchReview out;
  // apply_patch's own warnings are journaled by the engine; the review adds the findings.
  for (const Finding& finding : pre.new_findings) report(finding, out.diagnostics);
  if (should_reject(pre, options_.reject_on_warnings)) {
    out.accept = false;
    out.diagnostics.error(program.location,
                          fmt::format("the pre-patch check found {} new warning(s) and the engine "
                                      "rejects patches with warnings "
                                      "(--reject-patches-with-warnings)",
                                      pre.warning_count()),
                          "patch-has-warnings");
  }
  return out;
}

}  // namespace csl::analysis
