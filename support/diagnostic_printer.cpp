#include "support/diagnostic_printer.h"

#include <fmt/format.h>

#include <ostream>

namespace csl {
namespace {

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

const char* severity_color(Severity s) {
  switch (s) {
    case Severity::Note: return "\033[1;36m";
    case Severity::Warning: return "\033[1;35m";
    case Severity::Error: return "\033[1;31m";
  }
  return "";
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
  // Control bytes (binary input) would garble the terminal: show them as '?'.
  std::string shown;
  shown.reserve(line.size());
  for (char c : line) {
    auto u = static_cast<unsigned char>(c);
    shown.push_back(u < 0x20 && c != '\t' ? '?' : c);
  }
  if (shown.size() > 200) shown = shown.substr(0, 200) + "...";
  out << shown << '\n';
  if (location.column > 0 && location.column <= shown.size() + 1) {
    std::string pad;
    for (std::size_t i = 0; i + 1 < location.column; ++i) pad.push_back(shown[i] == '\t' ? '\t' : ' ');
    out << pad << "^\n";
  }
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
  if (ds.dropped_errors() > 0) {
    line += fmt::format(" ({} not shown: error limit reached)", ds.dropped_errors());
  }
  return line;
}

void print_diagnostics(std::ostream& out, const SourceManager& sources, const Diagnostics& ds,
                       const PrintOptions& options) {
  for (const Diagnostic& d : ds.sorted()) print_diagnostic(out, sources, d, options);
  std::string summary = summary_line(ds);
  if (!summary.empty()) out << summary << '\n';
}

}  // namespace csl
