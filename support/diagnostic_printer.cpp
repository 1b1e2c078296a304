#include "support/diagnostic_printer.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <ostream>
#include <sstream>
#include <string_view>

namespace csl {
namespace {

const char* severity_color(Severity s) {
  switch (s) {
    case Severity::Note: return "\033[1;36m";
    case Severity::Warning: return "\033[1;35m";
    case Severity::Error: return "\033[1;31m";
  }
  return "";
}

// At most this many bytes of a source line are shown: a window around the column (a
// whole file on one line must cost the same to print as a short line).
constexpr std::size_t kExcerptBytes = 200;

struct Excerpt {
  std::string text;                   // the window, with "..." where the line goes on
  std::optional<std::string> caret;   // the padding before '^', when the column is shown
};

// UTF-8 continuation bytes are not the start of a character.
bool continues(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

Excerpt excerpt_of(std::string_view line, std::uint32_t column) {
  std::size_t begin = 0;
  // Columns are 1-based bytes; a column far to the right gets a window that ends a
  // quarter of the width after it.
  if (column > kExcerptBytes) {
    begin = std::min<std::size_t>(column - 1 - kExcerptBytes * 3 / 4, line.size());
    while (begin > 0 && begin < line.size() && continues(line[begin])) --begin;
  }
  std::size_t end = std::min(line.size(), begin + kExcerptBytes);
  while (end < line.size() && end > begin && continues(line[end])) --end;
  Excerpt excerpt;
  const std::string_view shown = line.substr(begin, end - begin);
  const std::string_view before = begin > 0 ? "..." : "";
  excerpt.text.reserve(shown.size() + 6);
  excerpt.text += before;
  // Control bytes (binary input) would garble the terminal: show them as '?'.
  for (char c : shown) {
    auto u = static_cast<unsigned char>(c);
    excerpt.text.push_back(u < 0x20 && c != '\t' ? '?' : c);
  }
  if (end < line.size()) excerpt.text += "...";
  if (column > begin && column <= end + 1) {
    std::string pad(before.size(), ' ');
    for (std::size_t i = begin; i + 1 < column; ++i) pad.push_back(line[i] == '\t' ? '\t' : ' ');
    excerpt.caret = std::move(pad);
  }
  return excerpt;
}

void print_one(std::ostream& out, const SourceManager& sources, Severity severity,
               const Location& location, const std::string& message, const std::string& code,
               const PrintOptions& options) {
  std::string where = format_location(sources, location);
  if (!where.empty()) out << where << ": ";
  if (options.color) out << severity_color(severity);
  out << severity_name(severity) << ": ";
  if (options.color) out << "\033[0m";
  out << message;
  if (!code.empty()) out << " [" << code << "]";
  out << '\n';
  if (!options.show_source_line || !location.known()) return;
  if (static_cast<std::size_t>(location.file.index) >= sources.size()) return;
  std::string_view line = sources.file(location.file).line(location.line);
  if (line.empty()) return;
  Excerpt excerpt = excerpt_of(line, location.column);
  out << excerpt.text << '\n';
  if (excerpt.caret) out << *excerpt.caret << "^\n";
}

}  // namespace

std::string format_location(const SourceManager& sources, const Location& location) {
  if (!location.file.valid() || static_cast<std::size_t>(location.file.index) >= sources.size()) {
    return {};
  }
  const std::string& path = sources.file(location.file).path();
  if (location.line == 0) return path;
  if (location.column == 0) return fmt::format("{}:{}", path, location.line);
  return fmt::format("{}:{}:{}", path, location.line, location.column);
}

void print_diagnostic(std::ostream& out, const SourceManager& sources, const Diagnostic& d,
                      const PrintOptions& options) {
  print_one(out, sources, d.severity, d.location, d.message, d.code, options);
  for (const DiagnosticNote& note : d.notes) {
    print_one(out, sources, Severity::Note, note.location, note.message, {}, options);
  }
}

std::string summary_line(const Diagnostics& ds) {
  auto plural = [](std::size_t n, const char* word) {
    return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
  };
  std::string line;
  if (ds.error_count() > 0) line = plural(ds.error_count(), "error");
  if (ds.warning_count() > 0) {
    if (!line.empty()) line += " and ";
    line += plural(ds.warning_count(), "warning");
  }
  if (!line.empty()) line += " generated.";
  if (ds.dropped_errors() > 0) line += " " + plural(ds.dropped_errors(), "more error") + " not shown.";
  if (ds.dropped_warnings() > 0) line += " " + plural(ds.dropped_warnings(), "more warning") + " not shown.";
  return line;
}

void print_diagnostics(std::ostream& out, const SourceManager& sources, const Diagnostics& ds,
                       const PrintOptions& options) {
  for (const Diagnostic& d : ds.sorted()) print_diagnostic(out, sources, d, options);
  std::string summary = summary_line(ds);
  if (!summary.empty()) out << summary << '\n';
}

std::string diagnostics_text(const SourceManager& sources, const Diagnostics& ds,
                             const PrintOptions& options) {
  std::ostringstream out;
  print_diagnostics(out, sources, ds, options);
  return out.str();
}

}  // namespace csl
