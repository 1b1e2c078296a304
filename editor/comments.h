#pragma once
// The comments of a `.csl` text, attached to the nearest element so that the printer can
// write them back (`cslc fmt`). The text reader drops comments; this scanner reads them
// separately (it knows the syntax's string and comment rules, docs/SYNTAX.md "Words")
// and attaches each by the AST's locations:
// - a comment on a line of its own goes before the next element (or command) of the same
//   block, or before the block's '}' when none follows, or after the document at its end;
// - a comment after code on a line goes at the end of that element's (first) line, or
//   after the '}' it follows; one written inside an element spanning lines goes at the
//   end of its first line.
// Comments next to each other on one line stay together.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "frontend/text/text_printer.h"
#include "ir/ast.h"

namespace csl::editor {

struct ScannedComment {
  std::string text;            // `// ...` (trailing blanks dropped) or `/* ... */`
  std::uint32_t line = 0;      // 1-based, of its first character
  std::uint32_t column = 0;
  bool own_line = false;       // nothing but blanks before it on its line
};

// Every comment of a text, in order, one per comment as written.
std::vector<ScannedComment> scan_comments(std::string_view text);

class AttachedComments {
 public:
  // The comments of `text`, whose AST is `document` (read from that same text).
  AttachedComments(std::string_view text, const ast::Document& document);
  [[nodiscard]] const frontend::PrintedComments* find(const Location& location) const;
  [[nodiscard]] frontend::CommentLookup lookup() const {
    return [this](const Location& location) { return find(location); };
  }

 private:
  std::map<std::pair<std::uint32_t, std::uint32_t>, frontend::PrintedComments> by_position_;
};

}  // namespace csl::editor
