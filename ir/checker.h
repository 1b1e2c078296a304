#pragma once
// The structure checker (docs/SEMANTICS.md section 2). It reports every problem it
// finds, each at the element or attribute that causes it, and builds the Net only
// when the document is well formed.
//
// Load order (docs/SEMANTICS.md): an MCL document's elements are added in canonical
// order: at each scope transitions, then input arcs, then output arcs, then missions
// (recursively, the same rule inside), and at the root finally tokens then tasks;
// within a kind, document order. References may name elements anywhere in the document.
#include <optional>
#include <string>
#include <vector>

#include "ir/ast.h"
#include "ir/ids.h"
#include "ir/net.h"
#include "ir/net_limits.h"
#include "support/diagnostics.h"

namespace csl::ir {

// A TOKEN or TASK of an MCL document, resolved.
struct InitialTask {
  std::string id;
  MissionId mission;
  bool token = false;
  Location location;
};

struct LoadedController {
  Net net;
  std::vector<InitialTask> tasks;  // creation order: TOKENs, then TASKs, each in document order
};

// max_depth: how deep missions may nest (cslc/cslrun --max-depth); the Net keeps it.
std::optional<LoadedController> check_mcl(const ast::MclDocument& document, Diagnostics& diagnostics,
                                          std::size_t max_depth = kDefaultMaxMissionDepth);

// check_mcl's checks and diagnostics without building the Net (`cslc check`): true
// exactly when check_mcl would give a controller.
bool validate_mcl(const ast::MclDocument& document, Diagnostics& diagnostics,
                  std::size_t max_depth = kDefaultMaxMissionDepth);

// What can be checked without the running controller: primitives well formed, timers
// positive, ids and references inside each added subtree consistent, UPDATE id equal to
// the child's mid/id, UPDATE of a MISSION carries a primitive.
bool check_rpl_standalone(const ast::RplProgram& program, Diagnostics& diagnostics,
                          std::size_t max_depth = kDefaultMaxMissionDepth);

}  // namespace csl::ir
