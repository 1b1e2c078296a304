#pragma once
// Whether an RPL program stays inside an operator's scope (docs/SERVER.md, "Scopes"): a
// list of composite-mission ids. Every command must act inside one of them: ADD into a
// composite that is (or lies inside) a scope; DELETE and UPDATE of an element declared
// inside one; TOKEN and TASK elements of missions inside one. Composites added earlier in
// the same program into the scope count as inside.
#include <optional>
#include <string>
#include <vector>

#include "ir/ast.h"
#include "runtime/core/csl_state.h"

namespace csl::server {

struct ScopeViolation {
  std::size_t command = 0;  // 1-based
  std::string element;      // the element's id (or the task's)
  Location location;        // the command, in the submitted text
  std::string message;      // "command 2 (DELETE 'x'): 'x' is outside your scope (Z)"
};

std::optional<ScopeViolation> scope_violation(const runtime::CslState& state,
                                              const ast::RplProgram& program,
                                              const std::vector<std::string>& scope);

}  // namespace csl::server
