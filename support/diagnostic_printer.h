#pragma once
// Prints diagnostics clang-style:
//   FILE:LINE:COL: error: message
//   <the source line>
//       ^
#include <iosfwd>
#include <string>

#include "support/diagnostics.h"

namespace csl {

struct PrintOptions {
  bool show_source_line = true;
  bool color = false;
};

std::string format_location(const SourceManager& sources, const Location& location);
void print_diagnostic(std::ostream& out, const SourceManager& sources, const Diagnostic& d,
                      const PrintOptions& options = {});
// Prints all, sorted by position, then a summary line ("2 errors, 1 warning") when any.
void print_diagnostics(std::ostream& out, const SourceManager& sources, const Diagnostics& ds,
                       const PrintOptions& options = {});
std::string summary_line(const Diagnostics& ds);
// What print_diagnostics prints, as a string.
std::string diagnostics_text(const SourceManager& sources, const Diagnostics& ds,
                             const PrintOptions& options = {});

}  // namespace csl
