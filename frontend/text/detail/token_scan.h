#pragma once
// Internal (includes ANTLR): the first pass of the reader. It lexes the whole input into
// a token list before anything is parsed, and on the way
//   - reports lexical errors (unexpected characters, merged into runs; unterminated
//     strings and comments) and drops the bad characters,
//   - enforces the token limit and the '{' nesting limit, so that the recursive-descent
//     parser never sees input deep enough to overflow the stack.
#include <cstddef>
#include <memory>
#include <vector>

#include "antlr4-runtime.h"
#include "frontend/text/detail/error_sink.h"

namespace csl::frontend::detail {

struct ScanLimits {
  std::size_t max_tokens = 0;
  std::size_t max_depth = 0;
};

struct ScanResult {
  std::vector<std::unique_ptr<antlr4::Token>> tokens;  // the parser's tokens, EOF last
  bool stopped = false;   // a limit was hit: do not parse
  bool empty = false;     // no token but EOF (only blanks and comments)
};

ScanResult scan_tokens(antlr4::Lexer& lexer, const ScanLimits& limits, ErrorSink& sink);

}  // namespace csl::frontend::detail
