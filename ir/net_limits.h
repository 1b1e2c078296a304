#pragma once
// How deeply missions may nest: one number for every controller, however it was built
// (an MCL document, or RPL ADDs that each add one level under the last). A mission at the
// top level is at depth 1, a child of it at depth 2. The checker refuses a document or a
// patch whose resulting controller would be deeper (docs/XML.md, "Limits"), so every
// recursion over the mission tree (writers, the checker, removal, analysis) is bounded by
// it, and every controller the engine writes can be read back: in XML the deepest mission
// is an element at depth kMaxMissionDepth + 1 (under <MCL>, or <RPL><ADD_ACTION> for a
// patch adding at the top level), its TRAVEL and POINT two more, within libxml2's 256
// levels (frontend/xml/limits.h); in the text syntax it is inside kMaxMissionDepth '{'
// levels, within the text reader's 256. It is a constant, not an option, because
// libxml2's limit is fixed (lifting it needs XML_PARSE_HUGE, which also lifts the
// bounds on entity expansion).
#include <cstddef>

namespace csl::ir {

inline constexpr std::size_t kMaxMissionDepth = 250;

}  // namespace csl::ir
