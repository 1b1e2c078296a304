#pragma once
// Draws an MCL controller for Graphviz in the paper's style (Figures 2, 3, 5): each
// primitive mission a box listing its tasks with a filled (token) or empty (no token)
// circle, each transition a black bar, input arcs labelled with condition and action,
// composite missions as enclosing clusters.
#include <string>

#include "ir/ast.h"

namespace csl::frontend {

std::string write_dot(const ast::MclDocument& document);

}  // namespace csl::frontend
