#pragma once
// Internal: the fast path of the XML reader. A libxml2 SAX pass (no tree, no DTD
// validation run) that builds the AST of an MCL document directly, for the common case
// of a plainly valid one. It gives up (returns nullopt, reports nothing) at the first
// thing that is not plain: anything the converters (mcl_reader, primitive_xml) or the
// CSL DTD would object to, any libxml2 error or warning, comments, processing
// instructions, CDATA, a DOCTYPE, entity or character references, namespaces,
// standalone="yes", a limit reached, an RPL program. The reader then takes the full
// path (tree, validation, converters), which finds and words every problem; so no
// diagnostic ever comes from here, and what it builds is what the full path builds
// (the same ids, values and locations; tests compare the two).
#include <optional>

#include "frontend/xml/limits.h"
#include "ir/ast.h"
#include "support/source.h"

namespace csl::frontend::xml_detail {

std::optional<ast::Document> fast_read_mcl(const SourceManager& sources, SourceId file,
                                           const XmlLimits& limits = {});

}  // namespace csl::frontend::xml_detail
