#pragma once
// How deeply missions may nest: one number for every controller, however it was built
// (an MCL document, or RPL ADDs that each add one level under the last). A mission at the
// top level is at depth 1, a child of it at depth 2. The checker refuses a document or a
// patch whose resulting controller would be deeper than the run's limit (cslc and cslrun
// --max-depth, default kDefaultMaxMissionDepth; docs/XML.md, "Limits"), so every
// recursion over the mission tree (writers, the checker, removal, analysis) is bounded by
// it, and every controller the engine writes can be read back: the readers' own nesting
// limits follow the option (frontend::ReadOptions::element_depth()). The option is
// bounded by kMaxMissionDepthOption so that those recursions stay far within a thread's
// stack.
#include <cstddef>

namespace csl::ir {

inline constexpr std::size_t kDefaultMaxMissionDepth = 250;
inline constexpr std::size_t kMaxMissionDepthOption = 1000;

}  // namespace csl::ir
