#pragma once
// Resource limits of the XML reader. They stop bombs (entity expansion is refused
// outright, see docs/XML.md), not honest big files: the defaults admit a controller of
// well over 100,000 missions, and every tool can change them (cslc and cslrun
// --max-bytes / --max-elements). Nesting is bounded by libxml2 itself (256 levels
// without XML_PARSE_HUGE, which the reader never sets) and again by the AST conversion.
#include <cstddef>

namespace csl::frontend {

struct XmlLimits {
  std::size_t max_bytes = std::size_t{256} << 20;  // 256 MiB
  std::size_t max_elements = 4'000'000;
};

inline constexpr int kMaxXmlNesting = 256;

}  // namespace csl::frontend
