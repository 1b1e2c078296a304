#pragma once
// The operator server's located diagnostics (its error answers, docs/SERVER.md "API":
// lines and columns of the submitted text) turned back into csl::Diagnostics of the
// local file that was sent, so `cslc submit` prints them with the project's printer
// exactly as `cslc check` prints its own: the local file's name, line, caret, source line.
#include <string_view>

#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::client {

// Adds the diagnostics of an error answer's body, located in `file` (line 0: unlocated),
// to `out`. An answer without any (or not JSON) adds its "error" sentence, or `fallback`,
// as one unlocated error. Returns how many were added.
std::size_t add_server_diagnostics(std::string_view body, SourceId file, std::string_view fallback,
                                   Diagnostics& out);

}  // namespace csl::client
