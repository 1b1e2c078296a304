#pragma once
// The CSL state documents as XML (ir/state.h; CSL-SEMANTICS.md section 1, "State
// documents"; docs/XML.md): Task_State, Resource_State, Token_State. Reading is as safe
// as read_xml and validates against the embedded state DTD (csl_state_dtd()); writing
// is canonical (attributes in DTD order, numbers by csl::format_number) and valid.
#include <optional>
#include <string>

#include "ir/state.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::frontend {

// <Task_State agent_ID send_time> with TASK id mid creation_time status status_time
// [agent_ID step cost] and an optional TRAVEL/TRACK child (TaskRecord::definition).
std::optional<ir::TaskState> read_task_state(const SourceManager& sources, SourceId file,
                                             Diagnostics& diagnostics);
std::string write_task_state(const ir::TaskState& state);

// <Resource_State agent_ID send_time> with RESOURCE elements, as printed in the paper.
std::optional<ir::ResourceState> read_resource_state(const SourceManager& sources, SourceId file,
                                                     Diagnostics& diagnostics);
std::string write_resource_state(const ir::ResourceState& state);

// <Token_State> with TOKEN mid id.
std::optional<ir::TokenState> read_token_state(const SourceManager& sources, SourceId file,
                                               Diagnostics& diagnostics);
std::string write_token_state(const ir::TokenState& state);

}  // namespace csl::frontend
