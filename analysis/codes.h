#pragma once
// The stable codes of the analysis diagnostics (Diagnostic::code). docs/ANALYSIS.md
// explains each; tests and users match on them, so they never change meaning.
#include <span>
#include <string_view>

namespace csl::analysis::codes {

inline constexpr std::string_view kDeadTransition = "dead-transition";
inline constexpr std::string_view kNeverToken = "never-token";
inline constexpr std::string_view kDeadlock = "deadlock";
inline constexpr std::string_view kUnbounded = "unbounded";
inline constexpr std::string_view kConflict = "conflict";
inline constexpr std::string_view kConditionNeverHolds = "condition-never-holds";
inline constexpr std::string_view kCancelledNeedsRpl = "cancelled-needs-rpl";
inline constexpr std::string_view kTimerBelowPeriod = "timer-below-period";
inline constexpr std::string_view kRemovesNothing = "removes-nothing";
inline constexpr std::string_view kApproximate = "approximate";
inline constexpr std::string_view kSignalEnabled = "signal-enabled";
// Pre-patch check only.
inline constexpr std::string_view kPatchRejected = "patch-rejected";
inline constexpr std::string_view kPatchCancels = "patch-cancels-tasks";
inline constexpr std::string_view kPatchCascade = "patch-cascade";
inline constexpr std::string_view kNoTiming = "no-timing-estimate";

struct CodeInfo {
  std::string_view code;
  std::string_view summary;
};

// Every code with a one-line summary, in the order of docs/ANALYSIS.md.
std::span<const CodeInfo> all();

}  // namespace csl::analysis::codes
