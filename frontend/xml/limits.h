#pragma once
// Resource limits of the XML reader. They bound memory and time on hostile input; a
// real controller is far below them. Nesting is bounded by libxml2 itself (256 levels
// without XML_PARSE_HUGE, which the reader never sets) and again by the AST conversion.
#include <cstddef>

namespace csl::frontend {

inline constexpr std::size_t kMaxXmlInputBytes = std::size_t{16} * 1024 * 1024;
inline constexpr std::size_t kMaxXmlElements = 200'000;
inline constexpr int kMaxXmlNesting = 256;

}  // namespace csl::frontend
