#pragma once
// Reading a CSL file from disk and choosing its syntax: the one entry point the tools
// and the engine use, so every program treats files the same way.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "frontend/text/text_reader.h"
#include "frontend/xml/limits.h"
#include "ir/ast.h"
#include "ir/net_limits.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::frontend {

using Syntax = ast::Syntax;  // Xml or Text

// By extension (.xml / .csl) when it has one of those, else by content: XML when the
// first non-blank character (after an optional UTF-8 byte-order mark) is '<'.
Syntax detect_syntax(std::string_view path, std::string_view text);

// The size limits of every CSL input, in one place for the tools' options (cslc and
// cslrun --max-bytes, --max-elements, --max-tokens; docs/XML.md, docs/SYNTAX.md). They
// stop bombs, not honest big files: the defaults read a 1,000,000-mission controller.
struct ReadOptions {
  // Files larger than this are refused before reading.
  std::size_t max_bytes = XmlLimits{}.max_bytes;
  // XML elements in one document (the parser is stopped beyond).
  std::size_t max_elements = XmlLimits{}.max_elements;
  // Tokens of one text document (bounds the full reader's token list and parse tree).
  std::size_t max_tokens = TextLimits{}.max_tokens;
  // How deep missions may nest (--max-depth, ir/net_limits.h). The readers' nesting
  // limits (XML elements, text braces) follow it: element_depth().
  std::size_t max_depth = ir::kDefaultMaxMissionDepth;
  // The deepest mission in XML is an element under <RPL><ADD_ACTION>, with a TRAVEL and a
  // POINT below it: max_depth + 4 levels; 6 leaves room (the default: libxml2's 256).
  [[nodiscard]] std::size_t element_depth() const { return max_depth + 6; }
  // Off: a symbolic link is refused (files in folders others can write).
  bool follow_symlinks = true;
};

// Reads a whole file into the source manager. Errors (cannot open, not a regular file,
// too large, a read error) are reported at the file and give nothing. "-" reads
// standard input.
std::optional<SourceId> read_source(SourceManager& sources, const std::string& path,
                                    Diagnostics& diagnostics, const ReadOptions& options = {});

// Parses a source in the given syntax (or the detected one).
std::optional<ast::Document> parse(const SourceManager& sources, SourceId id,
                                   Diagnostics& diagnostics,
                                   std::optional<Syntax> syntax = std::nullopt,
                                   const ReadOptions& options = {});

// read_source + parse.
std::optional<ast::Document> load(SourceManager& sources, const std::string& path,
                                  Diagnostics& diagnostics, const ReadOptions& options = {});

}  // namespace csl::frontend
