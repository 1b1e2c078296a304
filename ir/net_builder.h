#pragma once
// Adding a batch of declarations (missions with their subtrees, transitions, arcs) into
// one scope of a Net: the shared step of loading an MCL document (into the empty Net's
// top level) and of an RPL ADD (into the top level or a composite). Ids must be new and
// unique; references may name elements of the batch (at any depth) or live elements of
// the Net. Everything is checked first; nothing is added unless all is well.
#include <optional>
#include <span>
#include <vector>

#include "ir/ast.h"
#include "ir/net.h"
#include "support/diagnostics.h"

namespace csl::ir {

// The entities added, in the order they were added (undo: unadd_last in reverse).
struct AddedEntities {
  std::vector<ElementKind> order;
  std::vector<MissionId> missions;
  std::vector<TransitionId> transitions;
  std::vector<InputArcId> input_arcs;
  std::vector<OutputArcId> output_arcs;
};

// elements: MISSION, TRANSITION, IARC, OARC (TOKEN/TASK are reported as misplaced).
// since: the time stamp of new input arcs (their timer reference). syntax: the one the
// elements were written in; the messages use its words (checker_messages.h). A mission
// that would nest deeper than net.max_depth() in the resulting Net is an error.
std::optional<AddedEntities> add_elements(Net& net, MissionId scope,
                                          std::span<const ast::Element* const> elements,
                                          double since, Diagnostics& diagnostics,
                                          ast::Syntax syntax = ast::Syntax::Xml);

// add_elements' checks of a batch added to the top level of an empty Net, without
// building it: true exactly when add_elements would succeed there, with the same
// diagnostics (what `cslc check` needs, without the Net's time and memory).
bool check_elements(std::span<const ast::Element* const> elements, Diagnostics& diagnostics,
                    ast::Syntax syntax = ast::Syntax::Xml,
                    std::size_t max_depth = kDefaultMaxMissionDepth);

// The same checks without a controller: ids unique within the batch, primitives and
// timers well formed, references that name batch elements of the right kind; references
// to elements outside the batch are not errors (the controller may hold them).
// scope_depth: how deep the target scope is known to be at least (mission_depth), so
// that a mission deeper than max_depth is reported without the controller.
bool check_elements_standalone(std::span<const ast::Element* const> elements,
                               Diagnostics& diagnostics, ast::Syntax syntax = ast::Syntax::Xml,
                               std::size_t scope_depth = 0,
                               std::size_t max_depth = kDefaultMaxMissionDepth);

}  // namespace csl::ir
