#pragma once
// The CSL document types, embedded into the binary at build time from csl.dtd and
// csl-state.dtd (see CMakeLists.txt): the reader never looks for a file at run time.
#include <string_view>

namespace csl::frontend {

// MCL controllers and RPL patch programs (docs/SEMANTICS.md section 1).
std::string_view csl_dtd();
// Task_State, Resource_State and Token_State documents.
std::string_view csl_state_dtd();

}  // namespace csl::frontend
