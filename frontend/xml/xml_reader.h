#pragma once
// Reads a CSL document in its XML syntax (docs/SEMANTICS.md section 1, docs/XML.md):
// an <MCL> controller or an <RPL> patch program, as the root element decides.
//
// The file is parsed by libxml2 without network access, entity expansion or external
// DTDs; a DOCTYPE that declares entities is rejected. The tree is validated against the
// embedded CSL DTD (csl_dtd()) and converted to the AST, which checks the same rules
// with clearer messages and adds those a DTD cannot say (numbers, exactly one of
// onStatus/timer, what UPDATE_ACTION may replace). Every problem is reported, located,
// in one pass; the structure rules of section 2 are the checker's, not the reader's.
#include <optional>

#include "frontend/xml/dtd.h"
#include "frontend/xml/limits.h"
#include "ir/ast.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::frontend {

// nullopt when any error was reported (warnings do not fail the read).
std::optional<ast::Document> read_xml(const SourceManager& sources, SourceId file,
                                      Diagnostics& diagnostics);

struct XmlReadOptions {
  // Plainly valid MCL documents are read in one SAX pass, without a tree or a validation
  // run (the same AST, much faster); anything else takes the full path. Off: always the
  // full path (tests compare the two).
  bool fast_path = true;
  XmlLimits limits;
};
std::optional<ast::Document> read_xml(const SourceManager& sources, SourceId file,
                                      Diagnostics& diagnostics, const XmlReadOptions& options);

}  // namespace csl::frontend
