#pragma once
// The canonical text of a document (docs/SYNTAX.md, "Canonical form"): two-space
// indentation, one element or command a line, scope and action always written, numbers
// by csl::format_number, ids quoted only when needed. Elements are written in the
// canonical order (the same as the canonical XML): in a composite mission transitions,
// iarcs, oarcs, missions; at the mcl root transitions, iarcs, oarcs, missions, tokens,
// tasks; document order within a kind. RPL commands keep their order.
// write_text(read_text(write_text(d))) == write_text(d).
#include <string>

#include "ir/ast.h"

namespace csl::frontend {

std::string write_text(const ast::Document& document);

}  // namespace csl::frontend
