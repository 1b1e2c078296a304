#include "analysis/codes.h"

#include <array>

namespace csl::analysis::codes {

std::span<const CodeInfo> all() {
  static constexpr std::array<CodeInfo, 15> kCodes = {{
      {kDeadTransition, "a transition can never fire"},
      {kNeverToken, "a mission can never hold a token"},
      {kDeadlock, "a reachable state leaves tokens that no transition can ever take"},
      {kUnbounded, "a cycle of moves makes a mission's tokens grow without bound"},
      {kConflict, "two transitions can be enabled at once and take tokens of the same mission"},
      {kConditionNeverHolds, "an input arc's condition can never hold"},
      {kCancelledNeedsRpl, "an onStatus=\"cancelled\" condition can only hold after an RPL cancellation"},
      {kTimerBelowPeriod, "a timer is shorter than the Publisher period"},
      {kRemovesNothing, "an input arc's remove action can never remove a token"},
      {kApproximate, "a part of the controller was analysed approximately"},
      {kSignalEnabled, "a transition can fire only when an external signal is set"},
      {kPatchRejected, "the patch does not apply"},
      {kPatchCancels, "the patch cancels tasks and releases their vehicles"},
      {kPatchCascade, "the patch deletes arcs through a cascade"},
      {kNoTiming, "no fleet: no timing estimate"},
  }};
  return kCodes;
}

}  // namespace csl::analysis::codes
