#include "editor/format.h"

#include <algorithm>
#include <vector>

#include "editor/comments.h"
#include "frontend/load.h"
#include "frontend/text/text_printer.h"
#include "frontend/text/text_reader.h"
#include "frontend/xml/xml_layout.h"

namespace csl::editor {
namespace {

std::vector<std::string> comment_texts(std::string_view text) {
  std::vector<std::string> texts;
  for (ScannedComment& c : scan_comments(text)) texts.push_back(std::move(c.text));
  std::sort(texts.begin(), texts.end());
  return texts;
}

std::optional<std::string> format_text(const SourceManager& sources, SourceId file, Diagnostics& diagnostics) {
  std::optional<ast::Document> document = frontend::read_text(sources, file, diagnostics);
  if (!document) return std::nullopt;
  const std::string_view text = sources.file(file).text();
  const AttachedComments comments(text, *document);
  std::string formatted = frontend::write_text(*document, comments.lookup());
  // A formatter that loses a comment cannot be used: check, and refuse rather than drop.
  if (comment_texts(text) != comment_texts(formatted)) {
    diagnostics.error(Location{file, 1, 1},
                      "cannot format this file without moving a comment out of place; "
                      "please report it (the file is left as it is)");
    return std::nullopt;
  }
  return formatted;
}

}  // namespace

std::optional<std::string> format_source(const SourceManager& sources, SourceId file, Diagnostics& diagnostics) {
  const SourceFile& source = sources.file(file);
  if (frontend::detect_syntax(source.path(), source.text()) == frontend::Syntax::Xml) {
    return frontend::layout_xml(sources, file, diagnostics);
  }
  return format_text(sources, file, diagnostics);
}

}  // namespace csl::editor
