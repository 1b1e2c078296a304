#pragma once
// The layout of a CSL XML document normalised, its content kept (`cslc fmt` on .xml):
// the XML declaration, one element a line, 2-space indentation, empty elements as
// <NAME ... />, the blank text between elements dropped. Comments, processing
// instructions, the DOCTYPE, the author's element order and attribute order are kept;
// attribute values are re-escaped the way the canonical writer does it. Unlike
// write_xml, nothing is reordered or defaulted: it normalises layout, not content.
#include <optional>
#include <string>

#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::frontend {

// Nothing when the text is not well-formed XML (the errors are reported).
std::optional<std::string> layout_xml(const SourceManager& sources, SourceId file, Diagnostics& diagnostics);

}  // namespace csl::frontend
