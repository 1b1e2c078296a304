#pragma once
// A stable, line-per-node text dump of a document (`cslc check --dump-ir`), used by
// golden tests: one node a line, children indented, attributes in a fixed order, each
// line ending with the node's source position.
#include <string>

#include "ir/ast.h"

namespace csl::ast {

// With with_locations, each node line ends with "@LINE:COL".
std::string dump(const Document& document, bool with_locations = true);

}  // namespace csl::ast
