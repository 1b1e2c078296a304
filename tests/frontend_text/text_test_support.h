#pragma once
// Helpers shared by the text front end tests: read a string or a file, and show
// diagnostics as "LINE:COL: message" lines.
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "frontend/text/text_reader.h"
#include "ir/ast_dump.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::frontend::testing {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

struct Parsed {
  std::optional<ast::Document> document;
  std::string errors;  // "LINE:COL: message\n" per diagnostic, in report order
};

inline Parsed parse(std::string text, const TextLimits& limits = {}) {
  SourceManager sources;
  SourceId id = sources.add("input.csl", std::move(text));
  Diagnostics diagnostics;
  Parsed result;
  result.document = read_text(sources, id, diagnostics, limits);
  for (const Diagnostic& d : diagnostics.all()) {
    result.errors += std::to_string(d.location.line) + ":" + std::to_string(d.location.column) + ": " +
                     d.message + "\n";
  }
  return result;
}

}  // namespace csl::frontend::testing
