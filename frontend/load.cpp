#include "frontend/load.h"

#include <fmt/format.h>

#include "frontend/text/text_reader.h"
#include "frontend/xml/xml_reader.h"
#include "support/file_reader.h"

namespace csl::frontend {
namespace {

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

Syntax detect_syntax(std::string_view path, std::string_view text) {
  if (ends_with(path, ".xml")) return Syntax::Xml;
  if (ends_with(path, ".csl")) return Syntax::Text;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  for (char c : text) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') continue;
    return c == '<' ? Syntax::Xml : Syntax::Text;
  }
  return Syntax::Text;
}

std::optional<SourceId> read_source(SourceManager& sources, const std::string& path,
                                    Diagnostics& diagnostics, const ReadOptions& options) {
  FileContents contents = read_file(path, FileReadOptions{options.max_bytes, options.follow_symlinks});
  if (contents.error) {
    // A diagnostic about the file itself is located at the file (line 0).
    SourceId id = sources.add(path, "");
    diagnostics.error(Location{id, 0, 0}, std::move(*contents.error));
    return std::nullopt;
  }
  return sources.add(path, std::move(contents.text));
}

std::optional<ast::Document> parse(const SourceManager& sources, SourceId id,
                                   Diagnostics& diagnostics, std::optional<Syntax> syntax,
                                   const ReadOptions& options) {
  const SourceFile& file = sources.file(id);
  Syntax chosen = syntax ? *syntax : detect_syntax(file.path(), file.text());
  if (chosen == Syntax::Xml) {
    XmlReadOptions xml;
    xml.limits = XmlLimits{options.max_bytes, options.max_elements, options.element_depth()};
    return read_xml(sources, id, diagnostics, xml);
  }
  TextLimits text;
  text.max_bytes = options.max_bytes;
  text.max_tokens = options.max_tokens;
  text.max_depth = options.element_depth();
  return read_text(sources, id, diagnostics, text);
}

std::optional<ast::Document> load(SourceManager& sources, const std::string& path,
                                  Diagnostics& diagnostics, const ReadOptions& options) {
  std::optional<SourceId> id = read_source(sources, path, diagnostics, options);
  if (!id) return std::nullopt;
  return parse(sources, *id, diagnostics, std::nullopt, options);
}

}  // namespace csl::frontend
