#pragma once
// The canonical order of a document's elements, one rule for every writer and for the
// load order of the checker (docs/SEMANTICS.md): transitions, input arcs, output arcs,
// missions, then (at the MCL root) tokens and tasks; within a kind, document order.
// Because loading follows the same order, canonicalising a file never changes what it does.
#include <vector>

#include "ir/ast.h"

namespace csl::ast {

// The position of a kind in the canonical order (0 first).
int canonical_rank(ir::ElementKind kind);

// The elements in canonical order (a stable sort by canonical_rank).
std::vector<const Element*> canonical_order(const std::vector<Element>& elements);

}  // namespace csl::ast
