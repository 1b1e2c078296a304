#pragma once
// The CSL state documents as XML (ir/state_documents.h; docs/SEMANTICS.md section 1, "State
// documents"; docs/XML.md): Task_State, Resource_State, Token_State. Reading is as safe
// as read_xml and validates against the embedded state DTD (csl_state_dtd()); writing
// is canonical (attributes in DTD order, numbers by csl::format_number) and valid.
#include <optional>
#include <string>

#include "ir/state_documents.h"
#include "ir/state_vocabulary.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::frontend {

// <Task_State agent_ID send_time> with TASK id mid creation_time status status_time
// [agent_ID step cost] and an optional TRAVEL/TRACK child (TaskRecord::definition).
std::optional<ir::TaskState> read_task_state(const SourceManager& sources, SourceId file,
                                             Diagnostics& diagnostics);
std::string write_task_state(const ir::TaskState& state);

// What a Resource_State document must hold beyond the DTD: every number of a RESOURCE
// in its range (ir/state_vocabulary.h: lat, lon, alt, angles, levels, times), a non-empty
// agent_id, one RESOURCE per agent; each error at its attribute. `velocity` is the
// range of velocity (the fleet file asks for a speed a vehicle can fly).
struct ResourceStateRules {
  ir::ValueRange velocity = ir::kVelocityRange;
};

// <Resource_State agent_ID send_time> with RESOURCE elements, as printed in the paper.
std::optional<ir::ResourceState> read_resource_state(const SourceManager& sources, SourceId file,
                                                     Diagnostics& diagnostics);
// The same with other rules (the fleet file's speeds).
std::optional<ir::ResourceState> read_resource_state_with(const SourceManager& sources,
                                                          SourceId file, Diagnostics& diagnostics,
                                                          const ResourceStateRules& rules);
std::string write_resource_state(const ir::ResourceState& state);

// <Token_State> with TOKEN mid id.
std::optional<ir::TokenState> read_token_state(const SourceManager& sources, SourceId file,
                                               Diagnostics& diagnostics);
std::string write_token_state(const ir::TokenState& state);

}  // namespace csl::frontend
