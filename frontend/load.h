#pragma once
// Reading a CSL file from disk and choosing its syntax: the one entry point the tools
// and the engine use, so every program treats files the same way.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "ir/ast.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::frontend {

using Syntax = ast::Syntax;  // Xml or Text

// By extension (.xml / .csl) when it has one of those, else by content: XML when the
// first non-blank character (after an optional UTF-8 byte-order mark) is '<'.
Syntax detect_syntax(std::string_view path, std::string_view text);

struct ReadOptions {
  // Files larger than this are refused before parsing (a mission file is kilobytes; a
  // 10,000-mission controller is a few megabytes).
  std::size_t max_bytes = std::size_t{64} << 20;
};

// Reads a whole file into the source manager. Errors (cannot open, not a regular file,
// too large) are reported at the file and give nothing. "-" reads standard input.
std::optional<SourceId> read_source(SourceManager& sources, const std::string& path,
                                    Diagnostics& diagnostics, const ReadOptions& options = {});

// Parses a source in the given syntax (or the detected one).
std::optional<ast::Document> parse(const SourceManager& sources, SourceId id,
                                   Diagnostics& diagnostics,
                                   std::optional<Syntax> syntax = std::nullopt);

// read_source + parse.
std::optional<ast::Document> load(SourceManager& sources, const std::string& path,
                                  Diagnostics& diagnostics, const ReadOptions& options = {});

}  // namespace csl::frontend
