#pragma once
// Helpers for the XML front end tests: read a text or a data file, look at the
// diagnostics, validate text with xmllint.
#include <optional>
#include <string>
#include <vector>

#include "frontend/xml/xml_reader.h"
#include "ir/ast.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::frontend::testing {

struct ReadResult {
  SourceManager sources;
  Diagnostics diagnostics;
  std::optional<ast::Document> document;
  // "LINE:COL: error: message", one per diagnostic, in report order.
  [[nodiscard]] std::vector<std::string> messages() const;
  [[nodiscard]] std::string all_messages() const;  // joined by newlines, for failure output
  // The first error whose message contains `part`; nullptr if none.
  [[nodiscard]] const Diagnostic* error_containing(const std::string& part) const;
};

std::string data_path(const std::string& name);
std::string read_file(const std::string& path);
ReadResult read_text(std::string text, std::string path = "test.xml", const XmlReadOptions& options = {});
ReadResult read_data(const std::string& name);

// Runs `xmllint --noout --dtdvalid DTD` on text written to a temporary file. Returns
// xmllint's stderr; empty means valid. dtd: a path under frontend/xml/.
std::optional<std::string> xmllint_errors(const std::string& text,
                                          const std::string& dtd = "csl.dtd");

}  // namespace csl::frontend::testing
