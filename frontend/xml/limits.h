#pragma once
// Resource limits of the XML reader. They stop bombs (entity expansion is refused
// outright, see docs/XML.md), not honest big files: the defaults admit a controller of
// well over 100,000 missions, and every tool can change them (cslc and cslrun
// --max-bytes / --max-elements). Element nesting follows --max-depth (ReadOptions::
// element_depth()): up to 256 levels libxml2 bounds it itself; beyond, the reader sets
// XML_PARSE_HUGE (libxml2 2.9.14 then has no depth limit of its own; entity declarations
// stay refused, so nothing else it lifts can be reached) and stops the parse at the limit.
#include <cstddef>

namespace csl::frontend {

struct XmlLimits {
  std::size_t max_bytes = std::size_t{256} << 20;  // 256 MiB
  std::size_t max_elements = 4'000'000;
  std::size_t max_depth = 256;  // element nesting
};

// libxml2's own nesting limit without XML_PARSE_HUGE.
inline constexpr int kMaxXmlNesting = 256;
// The deepest element nesting any --max-depth allows (a recursion guard of the tree
// readers, which run only on documents the parser let through).
inline constexpr int kMaxXmlNestingOption = 1024;

}  // namespace csl::frontend
