#pragma once
// Helpers that make checker messages useful: the words of the syntax the user wrote,
// where something was declared, the ids that do exist (a few, sorted), and the nearest
// one when a name looks like a typo.
#include <string>
#include <string_view>
#include <vector>

#include "ir/ast.h"
#include "ir/vocabulary.h"
#include "support/source.h"

namespace csl::ir {

// The words a checker message uses for elements and attributes: the XML names
// (MISSION, IARC, TRAVEL, DIMENSION, POINT) in a message about an XML document, the text
// syntax's keywords (mission, iarc, visit line, point) in one about a .csl document
// (docs/SYNTAX.md, "Mapping to the XML"). A message that differs between the two in
// more than its words spells both out through either().
class Words {
 public:
  explicit Words(ast::Syntax syntax) : text_(syntax == ast::Syntax::Text) {}

  [[nodiscard]] bool text() const { return text_; }
  // "MISSION" "TRANSITION" "IARC" "OARC" "TOKEN" "TASK" | "mission" ... "task"
  [[nodiscard]] std::string element(ElementKind kind) const;
  // "POINT 3" | "point 3" (index from 0, shown from 1)
  [[nodiscard]] std::string point(std::size_t index) const;
  [[nodiscard]] std::string either(std::string_view xml, std::string_view text) const {
    return std::string(text_ ? text : xml);
  }

 private:
  bool text_;
};

// "LINE:COL", "line LINE", or "an unknown position".
std::string describe(const Location& location);
// "; missions here are: 1, 2, 7" (at most `limit`, then ", ...") or "; there are no missions".
// candidates in any order (the first `limit` in natural order are listed). Adds
// "; did you mean '9'?" when closest_name finds one.
std::string known_ids_hint(std::string_view what, std::string_view wrong,
                           const std::vector<std::string>& candidates, std::size_t limit = 8);
// The candidate to suggest for an unknown name, or null: the one at the smallest
// optimal-string-alignment distance (Levenshtein plus adjacent transpositions), the
// first in natural order among equals, if that distance is at most |wrong| / 3 (rounded
// down). So names shorter than 3 characters get no suggestion (for "4" among "1", "2",
// any near miss is noise; the list of known ids is there), 3 to 5 characters one edit,
// 6 to 8 two ("patroll" -> "patrol"). docs/SYNTAX.md, "Checker messages".
const std::string* closest_name(std::string_view wrong, const std::vector<std::string>& candidates);
// Optimal-string-alignment distance, capped at cap+1.
std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t cap);

}  // namespace csl::ir
