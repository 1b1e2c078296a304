#pragma once
// Names of external signals (docs/SEMANTICS.md section 10): what a valid name is, and the
// note the checker gives once per name a document uses. A signal is not declared in
// MCL: any valid name may be used, and it is false until a source sets it.
#include <span>
#include <string_view>

#include "ir/ast.h"
#include "support/diagnostics.h"

namespace csl::ir {

// An identifier: a letter or '_', then letters, digits and '_' ([A-Za-z_][A-Za-z0-9_]*),
// so that it is also a file name (NAME.json) and a URL path segment as it stands.
[[nodiscard]] bool is_signal_name(std::string_view name);

// Checks the signal names and `clear` actions of the elements (recursively): an invalid
// name, `clear` on an arc whose condition is not a signal, and `at signal` on a
// primitive that is not a point, or with points, are errors. Reports one note for each
// distinct name, at its first use ("signal 'truck_seen' is set from outside the
// controller ...").
void check_signal_uses(std::span<const ast::Element* const> elements, Diagnostics& diagnostics,
                       ast::Syntax syntax);
// The same for an RPL program's ADD and UPDATE elements.
void check_signal_uses(const ast::RplProgram& program, Diagnostics& diagnostics);

}  // namespace csl::ir
