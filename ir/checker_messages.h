#pragma once
// Helpers that make checker messages useful: where something was declared, the ids
// that do exist (a few, sorted), and the nearest one when a name looks like a typo.
#include <string>
#include <string_view>
#include <vector>

#include "support/source.h"

namespace csl::ir {

// "LINE:COL", "line LINE", or "an unknown position".
std::string describe(const Location& location);
// "; missions here are: 1, 2, 7" (at most `limit`, then ", ...") or "; there are no missions".
// candidates in any order (the first `limit` in natural order are listed). Adds "; did you mean '9'?" when one is close to `wrong`.
std::string known_ids_hint(std::string_view what, std::string_view wrong,
                           const std::vector<std::string>& candidates, std::size_t limit = 8);
// Levenshtein distance, capped at cap+1.
std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t cap);

}  // namespace csl::ir
