#pragma once
// Internal: the fast path of the text reader, without ANTLR. A hand-written lexer and
// recursive-descent parser for the common case: an MCL document that is entirely
// valid. It builds exactly the AST that the ANTLR parser and the builder build (same
// ids, values and locations), and gives up (returns nullopt, reports nothing) at the
// first thing that is not plainly valid: any lexical, syntax or builder error, a limit
// reached, an RPL program. The reader then runs the full ANTLR path, which finds and
// words every problem; so diagnostics never come from here.
//
// It accepts a subset of the language of grammar/CSL.g4 and tokenizes as the generated
// lexer does (longest match, keywords before IDENT); tests compare the two readers.
#include <optional>

#include "frontend/text/text_reader.h"
#include "ir/ast.h"
#include "support/source.h"

namespace csl::frontend::detail {

std::optional<ast::Document> fast_read(const SourceFile& source, SourceId file, const TextLimits& limits);

}  // namespace csl::frontend::detail
