#pragma once
// Internal: the libxml2 step of every XML reader. Parses a source text into a libxml2
// tree, safely (no network, no entity expansion, no external subset, entity
// declarations rejected, bounded size and element count), reports libxml2's errors as
// located Diagnostics, and validates the tree against an embedded DTD. The DTD's
// validity errors are kept, not reported: the converters say most of them better and
// report only the rest (see ReadContext).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/xml/libxml_ptr.h"
#include "frontend/xml/limits.h"
#include "frontend/xml/source_positions.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::frontend::xml_detail {

struct ValidityError {
  const xmlNode* node = nullptr;  // the element libxml2 complains about (may be null)
  std::uint32_t line = 0;
  std::string message;
};

struct ParsedXml {
  DocPtr doc;
  SourcePositions positions;
  std::vector<ValidityError> validity_errors;
};

// what_roots names the expected roots for messages, e.g. "<MCL> or <RPL>".
std::optional<ParsedXml> parse_xml(const SourceManager& sources, SourceId file,
                                   std::string_view dtd, std::string_view what_roots,
                                   Diagnostics& diagnostics, const XmlLimits& limits = {});

}  // namespace csl::frontend::xml_detail
