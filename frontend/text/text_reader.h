#pragma once
// The text front end: reads the `.csl` syntax (docs/SYNTAX.md) into the document AST.
//
//   csl::Diagnostics diags;
//   std::optional<csl::ast::Document> doc = csl::frontend::read_text(sources, id, diags);
//
// Every problem is reported into `diagnostics` with its FILE:LINE:COL (1-based, columns
// in bytes), as many as one run can find (up to TextLimits::max_errors); the result is
// empty when any error was reported. Nothing throws: ANTLR's internal exceptions stop at
// this boundary. The limits below keep every input bounded in time, memory and stack.
#include <cstddef>
#include <optional>

#include "ir/ast.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::frontend {

struct TextLimits {
  // Larger inputs are rejected before lexing. Like every size limit it stops bombs, not
  // honest big files (a 100,000-mission controller is about 20 MB; cslc --max-bytes).
  std::size_t max_bytes = std::size_t{256} << 20;  // 256 MiB
  // Tokens the full (ANTLR) reader may see: bounds the memory of its token list and parse
  // tree. The fast path of valid controllers keeps no token list (cslc --max-tokens).
  std::size_t max_tokens = 40'000'000;
  // Nesting of '{' (the 'mcl {' or 'rpl {' block counts as one): deeper input is
  // rejected before parsing, so the recursive-descent parser cannot overflow the stack.
  std::size_t max_depth = 256;
  // The run stops after this many errors (0 = no limit).
  std::size_t max_errors = 50;
  // Valid MCL documents are read without ANTLR (the same AST, much faster); anything
  // else takes the full ANTLR path. Off: always the ANTLR path (tests compare the two).
  bool fast_path = true;
};

std::optional<ast::Document> read_text(const SourceManager& sources, SourceId file, Diagnostics& diagnostics);
std::optional<ast::Document> read_text(const SourceManager& sources, SourceId file, Diagnostics& diagnostics,
                                       const TextLimits& limits);

}  // namespace csl::frontend
