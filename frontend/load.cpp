#include "frontend/load.h"

#include <fmt/format.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "frontend/text/text_reader.h"
#include "frontend/xml/xml_reader.h"

namespace csl::frontend {
namespace {

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

std::string human_size(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20)) {
    return fmt::format("{:.1f} MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  }
  return fmt::format("{} bytes", bytes);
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
  // A diagnostic about the file itself is located at the file (line 0).
  auto file_error = [&](const std::string& message) {
    SourceId id = sources.add(path, "");
    diagnostics.error(Location{id, 0, 0}, message);
    return std::nullopt;
  };
  std::string text;
  if (path == "-") {
    std::ostringstream buffer;
    buffer << std::cin.rdbuf();
    text = buffer.str();
  } else {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) {
      return file_error(fmt::format("cannot open '{}': {}", path, std::strerror(errno)));
    }
    if (!S_ISREG(info.st_mode)) {
      return file_error(fmt::format("'{}' is not a regular file", path));
    }
    auto size = static_cast<std::size_t>(info.st_size);
    if (size > options.max_bytes) {
      return file_error(fmt::format("file is {}; the limit is {} (a CSL file this large is "
                                    "not a mission: check the path)",
                                    human_size(size), human_size(options.max_bytes)));
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) return file_error(fmt::format("cannot read '{}': {}", path, std::strerror(errno)));
    // One read of the size stat gave, then whatever the file grew by since.
    text.resize(size);
    in.read(text.data(), static_cast<std::streamsize>(size));
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (in) text.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) return file_error(fmt::format("error while reading '{}'", path));
  }
  if (text.size() > options.max_bytes) {
    return file_error(fmt::format("input is {}; the limit is {}", human_size(text.size()),
                                  human_size(options.max_bytes)));
  }
  return sources.add(path, std::move(text));
}

std::optional<ast::Document> parse(const SourceManager& sources, SourceId id,
                                   Diagnostics& diagnostics, std::optional<Syntax> syntax) {
  const SourceFile& file = sources.file(id);
  Syntax chosen = syntax ? *syntax : detect_syntax(file.path(), file.text());
  return chosen == Syntax::Xml ? read_xml(sources, id, diagnostics)
                               : read_text(sources, id, diagnostics);
}

std::optional<ast::Document> load(SourceManager& sources, const std::string& path,
                                  Diagnostics& diagnostics, const ReadOptions& options) {
  std::optional<SourceId> id = read_source(sources, path, diagnostics, options);
  if (!id) return std::nullopt;
  return parse(sources, *id, diagnostics);
}

}  // namespace csl::frontend
