#pragma once
// The canonical text of a document (docs/SYNTAX.md, "Canonical form"): two-space
// indentation, one element or command a line, scope and action always written, numbers
// by csl::format_number, ids quoted only when needed. Elements are written in the
// canonical order (the same as the canonical XML): in a composite mission transitions,
// iarcs, oarcs, missions; at the mcl root transitions, iarcs, oarcs, missions, tokens,
// tasks; document order within a kind. RPL commands keep their order.
// write_text(read_text(write_text(d))) == write_text(d).
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "ir/ast.h"

namespace csl::frontend {

std::string write_text(const ast::Document& document);

// Comments written back around an element, a command or the document (`cslc fmt`): each
// string is one comment as written (`// ...` or `/* ... */`), without indentation.
struct PrintedComments {
  std::vector<std::string> before;        // own lines before it
  std::string after;                      // at the end of its first line (after '{' for a block)
  std::vector<std::string> before_close;  // own lines before the '}' of its block
  std::string after_close;                // after the '}' of its block
  std::vector<std::string> after_lines;   // own lines after its last line (the document's end)
};
// Looked up by the location of an element, of a command (`add` ...) or of the document
// (`mcl`/`rpl`); null when it has none. Elements keep the canonical order, so a comment
// moves with the element it is attached to.
using CommentLookup = std::function<const PrintedComments*(const Location&)>;
std::string write_text(const ast::Document& document, const CommentLookup& comments);

// The text syntax's keyword for an element kind ("mission", "iarc", ...), as the printer
// writes it.
std::string_view text_keyword(ir::ElementKind kind);

}  // namespace csl::frontend
