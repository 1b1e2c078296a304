#pragma once
// Diagnostics are collected, never thrown: every phase reports into a Diagnostics
// and keeps going where it can, so one run shows as many problems as possible.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "support/source.h"

namespace csl {

enum class Severity { Note, Warning, Error };

// "note", "warning", "error": the word diagnostics print and JSON carries.
std::string_view severity_name(Severity severity);

struct DiagnosticNote {
  Location location;
  std::string message;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  Location location;
  std::string message;
  // A stable code for warnings that users may switch off or match (e.g. "dead-transition");
  // empty for errors that have no code.
  std::string code;
  std::vector<DiagnosticNote> notes;
};

// How many errors, and separately how many warnings, one collector keeps by default: a
// file or a patch with thousands of problems is reported by its first hundred and a
// count ("N more errors not shown"), so that printing, storing and journaling its
// diagnostics stays bounded. cslc changes it with --error-limit.
inline constexpr std::size_t kDefaultDiagnosticLimit = 100;

class Diagnostics {
 public:
  // limit: after this many errors (and, counted apart, this many warnings) further ones
  // are counted but not kept (0 = no limit). Notes always stay with their diagnostic.
  explicit Diagnostics(std::size_t limit = kDefaultDiagnosticLimit) : limit_(limit) {}

  Diagnostic& report(Severity severity, Location location, std::string message,
                     std::string code = {});
  Diagnostic& error(Location location, std::string message, std::string code = {}) {
    return report(Severity::Error, location, std::move(message), std::move(code));
  }
  Diagnostic& warning(Location location, std::string message, std::string code = {}) {
    return report(Severity::Warning, location, std::move(message), std::move(code));
  }
  // Appends every diagnostic of another collector (e.g. one made for a sub-step).
  void append(const Diagnostics& other);

  [[nodiscard]] bool has_errors() const { return error_count_ > 0; }
  [[nodiscard]] std::size_t error_count() const { return error_count_; }
  [[nodiscard]] std::size_t warning_count() const { return warning_count_; }
  // Errors (warnings) that were counted but not kept because the limit was reached.
  [[nodiscard]] std::size_t dropped_errors() const { return dropped_errors_; }
  [[nodiscard]] std::size_t dropped_warnings() const { return dropped_warnings_; }
  [[nodiscard]] std::size_t limit() const { return limit_; }
  [[nodiscard]] const std::vector<Diagnostic>& all() const { return items_; }
  // Sorted by position (stable: equal positions keep report order).
  [[nodiscard]] std::vector<Diagnostic> sorted() const;
  void clear();

 private:
  std::size_t limit_;
  std::size_t error_count_ = 0;
  std::size_t warning_count_ = 0;
  std::size_t dropped_errors_ = 0;
  std::size_t dropped_warnings_ = 0;
  std::vector<Diagnostic> items_;
  Diagnostic overflow_;  // receives reports beyond the limit
};

}  // namespace csl
