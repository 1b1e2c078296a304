#pragma once
// Internal (includes the generated parser): turns the parse tree into the document AST
// (ir/ast.h), a location on every node and every Ref. It also makes the checks the
// grammar leaves to it, each with its own message: string escapes and UTF-8, numbers
// out of range, duplicate primitive options, the reference frame (only INERTIAL), tokens
// and tasks inside a composite mission, and UPDATE of anything but a primitive mission
// or an input arc. It is safe on trees that ANTLR's error recovery left incomplete
// (missing children are skipped; the reader then discards the result).
#include <optional>

#include "CSLParser.h"
#include "frontend/text/detail/error_sink.h"
#include "ir/ast.h"

namespace csl::frontend::detail {

std::optional<ast::Document> build_document(grammar::CSLParser::DocumentContext* tree, ErrorSink& sink);

}  // namespace csl::frontend::detail
