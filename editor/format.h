#pragma once
// The canonical layout of a CSL file, its comments kept (`cslc fmt`, the language
// server's formatting; docs/EDITOR.md):
// - text (`.csl`): the canonical text of docs/SYNTAX.md ("Canonical form"), with every
//   comment written back next to the element it is attached to (editor/comments.h);
// - XML: the layout normalised, content, comments and element order kept
//   (frontend/xml/xml_layout.h).
// Both are idempotent: formatting formatted text changes nothing.
#include <optional>
#include <string>

#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::editor {

// Nothing when the file does not parse (its errors are reported). The syntax is chosen
// as frontend::parse chooses it (extension, else content).
std::optional<std::string> format_source(const SourceManager& sources, SourceId file, Diagnostics& diagnostics);

}  // namespace csl::editor
